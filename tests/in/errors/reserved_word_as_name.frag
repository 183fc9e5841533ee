#version 330 core
// GLSL reserves some words in every version for future use; glslang refuses them as names.
uniform float filter;
out vec4 c;
void main() { c = vec4(filter); }
