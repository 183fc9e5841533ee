#version 150
uniform bool on;
out vec4 o;
void main() {
    o = vec4(on + 1.0);
}
