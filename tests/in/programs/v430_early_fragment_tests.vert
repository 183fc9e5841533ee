#version 430
in vec3 position;
in vec3 inNormal;
out vec3 normal;
uniform mat4 mvp;
void main() { normal = inNormal; gl_Position = mvp * vec4(position, 1.0); }
