#version 150
in vec3 p;
uniform mat4 m;
void main() {
    gl_Position = vec4(m * p, 1.0);
}
