#version 150 compatibility
varying vec4 c;
uniform sampler2D t;
void main() { gl_FragColor = c * texture2D(t, vec2(0.5)); }
