#version 100
attribute vec2 p;
varying vec2 uv;
uniform sampler2D displacement;
void main() {
    uv = p;
    gl_Position = vec4(p + texture2DLod(displacement, p, 0.0).xy, 0.0, 1.0);
}
