#version 330
in vec4 p;
out vec4 c;
void main() { c = p; gl_Position = p; }
