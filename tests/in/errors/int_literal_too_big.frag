#version 330
out vec4 c;
void main() { int a = 4294967296; uint b = 0x1FFFFFFFFu; c = vec4(float(a), float(b), 0.0, 1.0); }
