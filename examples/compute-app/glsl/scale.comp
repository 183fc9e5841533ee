#version 450
// Scales an array by a factor given as a push constant; the count sits where its
// `layout(offset = 16)` places it (as Vulkan programs place one stage's push constants after
// another's).
layout(local_size_x = 64) in;

layout(push_constant) uniform Push {
    float factor;
    layout(offset = 16) uint count;
} push;

layout(std430, binding = 0) buffer Data {
    float data[];
};

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < push.count) {
        data[i] *= push.factor;
    }
}
