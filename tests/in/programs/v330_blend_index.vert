#version 330 core
// A fragment output's blend index (GLSL 3.30, GL_ARB_blend_func_extended).
in vec4 position;
void main() { gl_Position = position; }
