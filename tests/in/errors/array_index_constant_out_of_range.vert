#version 150
uniform vec4 c[4];
void main() {
    gl_Position = c[4];
}
