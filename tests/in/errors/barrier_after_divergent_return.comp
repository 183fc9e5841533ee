#version 450
// An invocation past the end returns before the barrier the others wait at: GLSL leaves it
// undefined (glslang takes it), WGSL forbids it.
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Data { uint count; float values[]; };
shared float tile[64];
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= count)
        return;
    tile[gl_LocalInvocationID.x] = values[i];
    barrier();
    values[i] = tile[63u - gl_LocalInvocationID.x];
}
