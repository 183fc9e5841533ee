#version 120
void main() { gl_FragData[100] = vec4(1.0); }
