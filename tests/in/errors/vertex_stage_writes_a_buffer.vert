#version 450
// WebGPU's vertex shaders may only read storage buffers: one that writes is refused at the
// buffer's declaration.
layout(set = 0, binding = 0) buffer Counters { uint drawn; } counters;
layout(location = 0) in vec3 position;
void main() {
    counters.drawn += 1u;
    gl_Position = vec4(position, 1.0);
}
