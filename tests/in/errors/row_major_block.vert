#version 330
layout(row_major) uniform;
uniform Transforms { mat4 model; };
in vec3 position;
void main() { gl_Position = model * vec4(position, 1.0); }
