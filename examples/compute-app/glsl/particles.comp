#version 450
// One step of a particle system: gravity and a drag factor (a specialization constant),
// integrated with the time step of a std140 uniform block.
layout(local_size_x = 64) in;

struct Particle {
    vec3 position;
    float mass;
    vec3 velocity;
    float age;
};

layout(std430, binding = 0) buffer Particles {
    Particle particles[];
};

layout(std140, binding = 1) uniform Sim {
    float dt;
    uint count;
    vec3 gravity;
} sim;

layout(constant_id = 0) const float DRAG = 1.0;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= sim.count) {
        return;
    }
    Particle p = particles[i];
    p.velocity = p.velocity * DRAG + sim.gravity * sim.dt;
    p.position += p.velocity * sim.dt;
    p.age += sim.dt;
    particles[i] = p;
}
