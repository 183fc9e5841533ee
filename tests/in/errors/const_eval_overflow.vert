#version 330
layout(location = 2147483647 * 4) in vec4 p;
void main() { gl_Position = p; }
