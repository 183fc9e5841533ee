#version 330
layout(location = -1) in vec4 p;
layout(location = 0) in vec4 q;
void main() { gl_Position = p + q; }
