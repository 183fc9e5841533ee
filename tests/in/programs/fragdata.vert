#version 120
attribute vec4 p;
varying vec3 n;
void main() { n = p.xyz; gl_Position = p; }
