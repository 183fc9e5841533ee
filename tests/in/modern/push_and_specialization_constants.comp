#version 450
// Specialization constants are WGSL overrides (SPIR-V and the other targets get their
// defaults); a push-constant block is wgpu's immediate data (warning W1008).
layout(local_size_x = 64) in;
layout(constant_id = 0) const float SCALE = 2.0;
layout(constant_id = 1) const int ITERATIONS = 4;
layout(push_constant) uniform Push { float offset; uint count; } push;
layout(std430, set = 0, binding = 0) buffer Values { float values[]; };
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) {
        return;
    }
    float v = values[i];
    for (int k = 0; k < ITERATIONS; k++) {
        v = v * SCALE + push.offset;
    }
    values[i] = v;
}
