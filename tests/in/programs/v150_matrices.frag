#version 150
out vec4 o;
uniform mat2 m2;
void main() {
    o = vec4(m2[0], m2[1]);
}
