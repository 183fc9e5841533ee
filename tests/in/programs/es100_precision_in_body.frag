#version 100
precision mediump float;
varying lowp vec4 col;
uniform bool invert;
void main() {
    precision highp float;
    highp vec4 c = col;
    if (invert) c = vec4(1.0) - c;
    gl_FragColor = c;
}
