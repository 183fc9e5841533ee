#version 450
// Members of a buffer block that ends in a runtime-sized array, read and written through the
// block's instance name: GLSL reads the member alone (naga's front end would load the whole
// block, which cannot be loaded).
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) buffer Particles {
    float dt;
    uint count;
    vec4 positions[];
} particles;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < particles.count) {
        particles.positions[i].xyz += particles.dt * particles.positions[i].w;
    }
}
