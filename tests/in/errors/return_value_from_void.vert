#version 150
void f() { return 1.0; }
void main() { f(); gl_Position = vec4(0.0); }
