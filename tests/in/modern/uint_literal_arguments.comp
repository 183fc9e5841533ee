#version 450
// An int literal beside a uint in min(), max() or clamp() converts to uint (GLSL 4.60,
// 4.1.10, implicit conversions; only the uint overload matches): beside a uint() constructor,
// a uint local, an anonymous block's uint member and gl_LocalInvocationIndex.
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) buffer Counts {
    uint count;
    float scale;
    uint results[];
};
void main() {
    uint stride = max(1, uint(round(scale)));
    uint limit = min(count, 256);
    uint lane = clamp(gl_LocalInvocationIndex, 0, 31);
    results[gl_GlobalInvocationID.x] = stride + limit + max(lane, 2) + clamp(stride, 1u, 8);
}
