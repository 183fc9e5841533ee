#version 330
#if 0
don't "stop"
#endif
out vec4 c;
void main() { c = vec4(1.0); }
