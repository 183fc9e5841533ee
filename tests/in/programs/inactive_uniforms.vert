#version 150
in vec4 p;
uniform vec4 used;
uniform vec4 unusedVert;
uniform float unusedScale;
void main() { gl_Position = p + used; }
