#version 400
uniform dmat4 m;
in vec4 p;
void main() { gl_Position = vec4(m * dvec4(p)); }
