#version 400 core
// A quad for the texture-forms GPU test: position and texture coordinate.
layout(location = 0) in vec2 aPosition;
layout(location = 1) in vec2 aUV;
out vec2 vUV;
void main()
{
    vUV = aUV;
    gl_Position = vec4(aPosition, 0.0, 1.0);
}
