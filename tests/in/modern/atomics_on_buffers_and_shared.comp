#version 450
// GLSL's atomic functions on a buffer's members and elements and on shared variables, uint
// and int: WGSL's atomics, the memory they touch given atomic types (naga's GLSL front end
// has none of them).
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) readonly buffer Values { uint values[]; };
layout(std430, set = 0, binding = 1) buffer Histogram { uint total; uint bins[16]; } histogram;
shared uint local_bins[16];
shared int low;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (gl_LocalInvocationIndex < 16u) {
        local_bins[gl_LocalInvocationIndex] = 0u;
    }
    barrier();
    uint v = values[i];
    atomicAdd(local_bins[v % 16u], 1u);
    uint before = atomicMax(histogram.total, v);
    atomicMin(low, int(v));
    barrier();
    if (gl_LocalInvocationIndex < 16u) {
        atomicAdd(histogram.bins[gl_LocalInvocationIndex], local_bins[gl_LocalInvocationIndex]);
    }
    atomicOr(histogram.bins[0], before & 1u);
}
