#version 450
// `layout(local_size_x_id = N) in;` (GLSL for Vulkan): the workgroup's size on that axis is
// specialization constant N. Declared with that id (x), it sizes WGSL's @workgroup_size as an
// override, which a pipeline's constants set, and gl_WorkGroupSize follows it; beside an
// explicit size (y) the size stays, and with no constant of that id (z) it is 1: each of
// those two warns W0307. (naga's WGSL writer had no form of gl_WorkGroupSize: an internal
// error.)
layout(constant_id = 3) const int GROUP = 64;
layout(local_size_x_id = 3, local_size_y = 2, local_size_y_id = 4, local_size_z_id = 5) in;
layout(std430, set = 0, binding = 0) buffer Data { uint values[]; };
void main() {
    values[gl_GlobalInvocationID.x] = uint(GROUP) + gl_WorkGroupSize.x;
}
