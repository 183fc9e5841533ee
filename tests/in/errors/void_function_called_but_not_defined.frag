#version 330
out vec4 c;
void foo(vec4 x);
void main() { foo(vec4(1.0)); c = vec4(1.0); }
