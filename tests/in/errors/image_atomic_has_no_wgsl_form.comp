#version 450
// Atomics on a storage image: WebGPU has none (E0344, with what to write instead).
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, r32ui) uniform uimage2D heads;
void main() {
    imageAtomicAdd(heads, ivec2(gl_GlobalInvocationID.xy), 1u);
}
