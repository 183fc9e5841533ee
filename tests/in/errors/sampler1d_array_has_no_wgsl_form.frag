#version 330
uniform sampler1DArray t;
out vec4 c;
void main() { c = vec4(1.0); }
