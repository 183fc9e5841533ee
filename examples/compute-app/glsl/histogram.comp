#version 450
// A histogram of 16 bins: each invocation adds one to its value's bin. The workgroup's width
// is specialization constant 0 (`local_size_x_id`), 32 unless a pipeline sets it; `widest`
// ends one past the largest gl_LocalInvocationID.x that ran, the width the GPU ran.
layout(constant_id = 0) const uint GROUP = 32;
layout(local_size_x_id = 0) in;

layout(std430, binding = 0) readonly buffer Values {
    uint count;
    uint values[];
};

layout(std430, binding = 1) buffer Bins {
    uint bins[16];
    uint widest;
};

void main() {
    uint i = gl_GlobalInvocationID.x;
    atomicMax(widest, gl_LocalInvocationID.x + 1u);
    if (i < count) {
        atomicAdd(bins[values[i] % 16u], 1u);
    }
}
