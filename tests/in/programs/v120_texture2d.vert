#version 120
attribute vec3 position;
attribute vec2 texcoord;
varying vec2 v_uv;
uniform mat4 mvp;
uniform float height;
void main() {
    float h = height * texcoord.x;
    v_uv = texcoord;
    gl_Position = mvp * vec4(position + vec3(0.0, h, 0.0), 1.0);
}
