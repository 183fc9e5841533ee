#version 450
// Arrays sized by a specialization constant (a shared array, a buffer member): the size is
// the constant's default, warning W0309. A `writeonly` buffer is WGSL's read-write one (GLSL
// forbids reading it, so the program is the same).
layout(local_size_x = 64) in;
layout(constant_id = 0) const int TILE = 64;
layout(constant_id = 1) const int LEVELS = 4;
layout(std430, binding = 0) readonly buffer Input { vec4 points[]; };
layout(std430, binding = 1) writeonly buffer Output { uint counts[LEVELS]; vec4 sums[]; };
shared vec4 tile[TILE];
void main() {
    uint i = gl_LocalInvocationID.x;
    tile[i] = points[gl_GlobalInvocationID.x];
    barrier();
    vec4 sum = vec4(0.0);
    for (int k = 0; k < TILE; k++) {
        sum += tile[k];
    }
    sums[gl_WorkGroupID.x] = sum;
    counts[min(i, uint(LEVELS - 1))] = i;
}
