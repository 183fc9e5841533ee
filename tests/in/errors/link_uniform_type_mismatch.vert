#version 150
uniform float scale;
void main() { gl_Position = vec4(scale); }
