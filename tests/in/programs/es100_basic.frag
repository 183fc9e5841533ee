#version 100
precision mediump float;
varying vec2 v_texcoord;
uniform sampler2D u_texture;
uniform lowp vec4 u_color;
void main() {
    gl_FragColor = texture2D(u_texture, v_texcoord) * u_color;
}
