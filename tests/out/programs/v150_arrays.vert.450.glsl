#version 450
layout(location = 0) in vec4 p;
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
    float w = 0.0;
    for (int k = 0; k < 4; k++) w += glint_at_weights(int(k));
    vec2 o = glint_at_offsets(int(0)) + glint_at_offsets(int(int(gl_VertexIndex) % 3)) + glint_at_rots(int(1)) * glint_at_offsets(int(2));
    vec3 d = dirs[1] * float(glint_at_ids(int(2)));
    float f = glint_at_flags(int(1)) ? 1.0 : 0.0;
    gl_Position = p * w + vec4(o, d.x, f) + colors[1];
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
