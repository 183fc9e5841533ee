#version 150 compatibility
attribute vec4 p;
varying vec4 c;
uniform vec4 col;
void main() { c = col; gl_Position = p; }
