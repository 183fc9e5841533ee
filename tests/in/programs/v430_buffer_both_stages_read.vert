#version 430
// A storage buffer both stages read, declared without `readonly`: each stage reads it as
// WGSL's read-only storage (WebGPU's vertex stage may only read storage, and one bind group
// entry serves both stages).
layout(std430, binding = 0) buffer Palette { vec4 colors[4]; } palette;
in vec3 position;
out vec4 tint;
void main() {
    tint = palette.colors[gl_VertexID % 4];
    gl_Position = vec4(position, 1.0);
}
