#version 150
#ifndef LIGHTS
#error LIGHTS must be defined
#endif
void main() { gl_Position = vec4(0.0); }
