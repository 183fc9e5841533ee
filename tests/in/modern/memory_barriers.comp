#version 450
// GLSL's memory barriers (GLSL 4.60, 8.17), which naga's GLSL front end lacks: each orders the
// memory it names (SPIR-V's OpMemoryBarrier; WGSL, with no barrier on memory alone, its
// workgroup or storage barrier, which orders at least as much).
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) buffer Data { float values[]; };
shared float tile[64];
void main() {
    uint i = gl_LocalInvocationIndex;
    tile[i] = values[gl_GlobalInvocationID.x];
    memoryBarrierShared();
    barrier();
    float sum = tile[(i + 1u) % 64u] + tile[i];
    groupMemoryBarrier();
    barrier();
    values[gl_GlobalInvocationID.x] = sum;
    memoryBarrierBuffer();
    memoryBarrier();
}
