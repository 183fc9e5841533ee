#version 450
// A histogram of 16 bins: each invocation adds one to its value's bin.
layout(local_size_x = 32) in;

layout(std430, binding = 0) readonly buffer Values {
    uint count;
    uint values[];
};

layout(std430, binding = 1) buffer Bins {
    uint bins[16];
};

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < count) {
        atomicAdd(bins[values[i] % 16u], 1u);
    }
}
