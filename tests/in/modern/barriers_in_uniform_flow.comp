#version 450
// Barriers every invocation of the workgroup reaches: in loops bounded by a uniform, under a
// uniform condition, after an early return that is uniform, and in a function.
layout(local_size_x = 64) in;
layout(std140, binding = 0) uniform Params { uint count; uint passes; };
layout(std430, binding = 1) buffer Data { float values[]; };
shared float tile[64];
void exchange(uint l) {
    barrier();
    float mine = tile[l];
    barrier();
    tile[63u - l] = mine;
}
void main() {
    if (passes == 0u)
        return;
    uint l = gl_LocalInvocationID.x;
    uint base = gl_WorkGroupID.x * 64u;
    for (uint p = 0u; p < passes; p++) {
        uint i = base + l;
        tile[l] = i < count ? values[i] : 0.0;
        if (passes > 1u) {
            memoryBarrierShared();
            barrier();
        }
        exchange(l);
        barrier();
        if (i < count)
            values[i] = tile[l];
    }
}
