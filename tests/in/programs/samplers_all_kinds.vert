#version 150
in vec4 p;
out vec3 dir;
void main() {
    dir = p.xyz;
    gl_Position = p;
}
