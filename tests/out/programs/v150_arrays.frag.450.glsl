#version 450
layout(location = 0) out vec4 o;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 weights[4];
    vec4 offsets[3];
    vec3 dirs[2];
    vec4 colors[2];
    ivec4 ids[3];
    vec4 rots[4];
    uvec4 flags[2];
};
float glint_at_weights(int i) {
    return weights[i].x;
}
vec2 glint_at_offsets(int i) {
    return offsets[i].xy;
}
int glint_at_ids(int i) {
    return ids[i].x;
}
mat2 glint_at_rots(int i) {
    return mat2(rots[2 * (i) + 0].xy, rots[2 * (i) + 1].xy);
}
bool glint_at_flags(int i) {
    return (flags[i].x != 0u);
}
void main() {
    float[4] all = (float[4](weights[0].x, weights[1].x, weights[2].x, weights[3].x));
    o = vec4(all[0], all[1], glint_at_weights(int(2)), glint_at_weights(int(3)));
}
