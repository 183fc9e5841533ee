#version 450
// `layout(local_size_x_id = N) in;` (GLSL for Vulkan): the workgroup's size on that axis is
// specialization constant N, here with a declaration that gives its default (x), beside an
// explicit size (y), and with none, whose default is 1 (z). naga writes WGSL's
// @workgroup_size as numbers: each becomes its default, warning W0307. gl_WorkGroupSize is
// that size (naga's WGSL writer had no form of the built-in: an internal error).
layout(constant_id = 3) const int GROUP = 64;
layout(local_size_x_id = 3, local_size_y = 2, local_size_y_id = 4, local_size_z_id = 5) in;
layout(std430, set = 0, binding = 0) buffer Data { uint values[]; };
void main() {
    values[gl_GlobalInvocationID.x] = uint(GROUP) + gl_WorkGroupSize.x;
}
