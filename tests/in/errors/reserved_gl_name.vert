#version 150
uniform float gl_Scale;
void main() { gl_Position = vec4(gl_Scale); }
