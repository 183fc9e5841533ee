#version 450
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { uint result; };
void main() {
    uint counter = 0u;
    result = atomicAdd(counter, 1u);
}
