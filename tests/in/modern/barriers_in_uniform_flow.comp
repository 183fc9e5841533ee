#version 450
// Barriers every invocation of the workgroup reaches: in loops bounded by a uniform or by a
// buffer's length, under a uniform condition, after an early return that is uniform, after a
// switch on the invocation's index whose cases end in `break` (a break ends the switch), and
// in a function.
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
    float v = 0.0;
    switch (int(l) & 1) {
    case 0: {
        v = 1.0;
        break;
    }
    default: {
        v = 2.0;
        break;
    }
    }
    tile[l] = v;
    barrier();
    for (uint k = 0u; k < uint(values.length()); k += 64u) {
        barrier();
    }
}
