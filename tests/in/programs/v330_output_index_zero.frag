#version 330 core
// `layout(location = 0, index = 0)`: index 0 is the default, and asks for no dual-source
// blending.
layout(location = 0, index = 0) out vec4 color;
uniform vec4 tint;
void main() { color = tint; }
