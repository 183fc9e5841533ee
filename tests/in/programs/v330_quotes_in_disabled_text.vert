#version 330
#if 0
The author's "old" version
#endif
in vec4 p;
void main() { gl_Position = p; }
