#version 100
precision highp float;
varying vec2 uv;
uniform samplerCube env;
uniform sampler2D displacement;
void main() {
    gl_FragColor = textureCube(env, vec3(uv, 1.0)) + texture2D(displacement, uv);
}
