#version 150
in vec4 p;
uniform float a;
uniform vec3 b;
uniform mat4 m;
void main() { gl_Position = m * p * a + vec4(b, 0.0); }
