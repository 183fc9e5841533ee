#version 400 core
// Constructs WGSL lacks, as glint lowers them, drawn by the runtime's texture-forms test: the
// top half samples the element uPick of a sampler array (a non-constant index: one call per
// element, the chosen one runs), the bottom half a rectangle texture in texel coordinates
// (divided by its size), one texel column per quarter of the frame.
uniform sampler2D uLayers[3];
uniform sampler2DRect uRect;
uniform int uPick;
in vec2 vUV;
out vec4 fragColor;
void main()
{
    if (vUV.y < 0.5) {
        fragColor = texture(uLayers[uPick], vec2(0.5));
    } else {
        fragColor = texture(uRect, vec2(floor(vUV.x * 4.0) + 0.5, 0.5));
    }
}
