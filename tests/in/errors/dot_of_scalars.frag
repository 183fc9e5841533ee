#version 330
// GLSL's dot() takes two floats too; glint's front end (naga's) has no such form, and the
// error says what to write instead.
uniform float a;
uniform float b;
out vec4 color;
void main() { color = vec4(dot(a, b)); }
