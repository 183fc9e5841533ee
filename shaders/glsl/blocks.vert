#version 330
// Loose uniforms and a uniform block in one program: the runtime binds each block's buffer
// (glint-runtime's tests/textures.rs draws it).
in vec2 aPosition;
in vec2 aUV;
out vec2 vUV;
uniform vec2 uScale;
layout(std140) uniform Transform {
    vec2 offset;
};
void main()
{
    vUV = aUV;
    gl_Position = vec4(aPosition * uScale + offset, 0.0, 1.0);
}
