#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) flat in vec4 color;
void main() { fragColor = color; }
