#version 450
layout(std140, set = 0, binding = 1) uniform Material {
    vec4 baseColor;
    vec4 roughness[2];
    uvec2 flags;
};
float glint_at_Material_roughness(int i) {
    return roughness[i].x;
}
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 color;
void main() {
    color = baseColor * glint_at_Material_roughness(int(1));
    if ((notEqual(flags, uvec2(0u))).y) color.rg += vUv;
}
