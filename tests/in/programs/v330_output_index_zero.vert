#version 330 core
// A fragment output at index 0 (GLSL 3.30, GL_ARB_blend_func_extended).
in vec4 position;
void main() { gl_Position = position; }
