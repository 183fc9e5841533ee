#version 110
attribute vec4 aPosition;
attribute vec3 aColor;
varying vec3 vColor;
uniform mat4 uMVP;
void main() {
    vColor = aColor;
    gl_Position = uMVP * aPosition;
}
