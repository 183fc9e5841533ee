#version 150
uniform vec2 scale;
void main() { gl_FragColor = vec4(scale, 0.0, 1.0); }
