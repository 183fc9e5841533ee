#version 330
out vec4 c;
void main() { c = vec4(gl_PointCoord, 0.0, 1.0); }
