#version 150

// in fragment shader
in vec4 color;

void main()
{
    gl_FragColor = color;
}
