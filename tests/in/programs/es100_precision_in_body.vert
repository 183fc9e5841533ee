#version 100
attribute vec3 pos;
varying lowp vec4 col;
uniform mediump float scale;
void main() {
    highp vec4 p = vec4(pos * scale, 1.0);
    col = vec4(pos, 1.0);
    gl_Position = p;
}
