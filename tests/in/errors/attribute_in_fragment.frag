#version 120
attribute vec4 c;
void main() { gl_FragColor = c; }
