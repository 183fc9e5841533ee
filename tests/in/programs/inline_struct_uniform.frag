#version 150
in vec4 c;
void main() { gl_FragColor = c; }
