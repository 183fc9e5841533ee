#version 450
// GLSL 4.60, 4.1.9: `uint[] values;` and `uint values[];` declare the same runtime-sized
// array, the last member of a buffer block.
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) buffer Counts {
    uint total;
    uint[] values;
};
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < total) {
        values[i] = values[i] * 2u + total;
    }
}
