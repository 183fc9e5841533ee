#version 150
out vec4 o;
void main() {
    vec4 c = vec4(1.0)
    o = c;
}
