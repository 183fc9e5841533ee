#version 150
in vec2 p;
void main() {
    gl_Position = vec4(p.z);
}
