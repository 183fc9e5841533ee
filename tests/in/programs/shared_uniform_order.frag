#version 150
uniform vec2 onlyFrag;
uniform vec3 b;
uniform float a;
uniform vec4 onlyFrag2;
void main() { gl_FragColor = vec4(b, a) + vec4(onlyFrag, 0.0, 0.0) + onlyFrag2; }
