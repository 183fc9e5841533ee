OF_GLSL_SHADER_HEADER

uniform vec4 mouseColor;

void main()
{
    gl_FragColor = mouseColor;
}
