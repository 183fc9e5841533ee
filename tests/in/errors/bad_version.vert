#version 151
void main() { gl_Position = vec4(0.0); }
