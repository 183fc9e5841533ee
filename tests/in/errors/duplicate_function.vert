#version 150
float f() { return 1.0; }
float f() { return 2.0; }
void main() { gl_Position = vec4(f()); }
