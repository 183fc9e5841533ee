#version 150
#define N 1
#define N 2
void main() { gl_Position = vec4(N); }
