#version 450
// A storage image written and a storage buffer read by a compute shader, with shared memory
// and barrier() (a workgroup barrier, as WGSL's workgroupBarrier).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8) uniform writeonly image2D result;
layout(set = 0, binding = 1, r32f) uniform readonly image2D heights;
layout(std430, set = 0, binding = 2) readonly buffer Palette { vec4 colors[]; } palette;
shared float tile[64];
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    tile[gl_LocalInvocationIndex] = imageLoad(heights, p).r;
    barrier();
    float h = tile[63u - gl_LocalInvocationIndex];
    ivec2 size = imageSize(result);
    if (p.x < size.x && p.y < size.y) {
        imageStore(result, p, palette.colors[uint(h * 15.0)]);
    }
}
