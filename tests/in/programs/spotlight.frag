#version 150
in vec4 color;
void main() { gl_FragColor = color; }
