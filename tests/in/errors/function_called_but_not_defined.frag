#version 330
out vec4 c;
float foo(vec4 x);
void main() { c = vec4(foo(vec4(1.0))); }
