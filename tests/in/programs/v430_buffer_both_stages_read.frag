#version 430
layout(std430, binding = 0) buffer Palette { vec4 colors[4]; } palette;
in vec4 tint;
out vec4 color;
void main() { color = tint * palette.colors[0]; }
