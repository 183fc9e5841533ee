#version 430
out float a[65536][65536];
void main() { gl_Position = vec4(1.0); }
