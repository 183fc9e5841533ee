#version 450
layout(std430, set = 0, binding = 0) buffer Palette { vec4 colors[4]; } palette;
layout(location = 0) in vec4 tint;
layout(location = 0) out vec4 color;
void main() { color = tint * palette.colors[0]; }
