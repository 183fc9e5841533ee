#version 420
layout(std140, binding = 2) uniform Camera { mat4 viewProjection; };
out vec4 color;
void main() { color = viewProjection[0]; }
