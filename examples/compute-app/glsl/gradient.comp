#version 450
// Writes a colour ramp into a storage image, one texel an invocation.
layout(local_size_x = 8, local_size_y = 8) in;

layout(rgba8, binding = 0) uniform writeonly image2D ramp;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(ramp);
    if (p.x >= size.x || p.y >= size.y) {
        return;
    }
    imageStore(ramp, p, vec4(float(p.x) / 15.0, float(p.y) / 15.0, 0.5, 1.0));
}
