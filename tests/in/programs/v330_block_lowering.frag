#version 330
layout(std140) uniform Material {
    vec4 baseColor;
    float roughness[2];
    bvec2 flags;
};
in vec2 vUv;
out vec4 color;
void main() {
    color = baseColor * roughness[1];
    if (flags.y) color.rg += vUv;
}
