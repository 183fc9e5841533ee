#version 410
in vec2 p;
void main() { gl_Position = vec4(p, 0.0, 1.0); }
