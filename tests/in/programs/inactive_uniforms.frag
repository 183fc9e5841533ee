#version 150
uniform vec3 unusedFrag;
void main() { gl_FragColor = vec4(1.0); }
