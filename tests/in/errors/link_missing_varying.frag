#version 150
in vec4 colour;
void main() { gl_FragColor = colour; }
