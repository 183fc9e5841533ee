#version 150
in vec4 color;
out vec4 o;
void main() {
    color = vec4(1.0);
    o = color;
}
