#version 140
in float shade;
out vec4 c;
void main() { c = vec4(shade); }
