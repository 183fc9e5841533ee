#version 150
flat in vec4 color;
void main() { gl_FragColor = color; }
