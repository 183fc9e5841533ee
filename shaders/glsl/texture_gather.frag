#version 400 core
// textureGather, drawn by the runtime's texture-forms test: at the centre of a 2x2 texture it
// returns one component of each of the four texels, in GLSL's order (4.60, 8.9.4): texels
// (0, 1), (1, 1), (1, 0), (0, 0); the left half of the frame gathers red (the default
// component), the right half green.
uniform sampler2D uGrid;
uniform float uScale;
in vec2 vUV;
out vec4 fragColor;
void main()
{
    vec4 red = textureGather(uGrid, vec2(0.5));
    vec4 green = textureGather(uGrid, vec2(0.5), 1);
    fragColor = (vUV.x < 0.5 ? red : green) * uScale;
}
