#version 150
out vec4 o;
void f() {}
void main() {
    o = vec4(f());
}
