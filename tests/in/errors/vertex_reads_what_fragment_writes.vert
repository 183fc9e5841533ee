#version 430
// The vertex shader reads a buffer the fragment shader writes: one bind group entry holds it
// for both, and WebGPU's entries a vertex shader sees are read-only.
layout(std430, binding = 0) buffer Counters { vec4 tint; float hits; } counters;
in vec3 position;
void main() { gl_Position = vec4(position * counters.tint.x, 1.0); }
