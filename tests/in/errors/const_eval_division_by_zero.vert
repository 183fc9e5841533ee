#version 330
const int n = 2;
uniform float weights[4 / (n - 2)];
void main() { gl_Position = vec4(weights[0]); }
