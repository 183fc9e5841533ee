#version 150
out vec4 color;
void main() { color = vec4(1.0); gl_Position = vec4(0.0); }
