#version 150
in vec4 p;
out vec4 sample;
void main() { sample = p; gl_Position = p; }
