#version 150
#if 1
void main() { gl_Position = vec4(0.0); }
