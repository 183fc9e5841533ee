#version 450
// atomicCompSwap (GLSL 4.60, 8.11) on a buffer's element and a shared int: the value it read,
// `data` stored where that value equals `compare`. GLSL's is strong, WGSL's
// atomicCompareExchangeWeak may fail spuriously, so the WGSL tries again until it exchanged or
// the value differs.
layout(local_size_x = 32) in;
layout(std430, set = 0, binding = 0) buffer Slots { uint owner[64]; uint claimed; };
shared int lock;
void main() {
    uint id = gl_GlobalInvocationID.x + 1u;
    if (gl_LocalInvocationIndex == 0u) {
        lock = 0;
    }
    barrier();
    uint slot = id % 64u;
    if (atomicCompSwap(owner[slot], 0u, id) == 0u) {
        atomicAdd(claimed, 1u);
    }
    int before = atomicCompSwap(lock, 0, int(id));
    atomicCompSwap(owner[0], id, 0u);
    if (before != 0) {
        owner[1] = uint(before);
    }
}
