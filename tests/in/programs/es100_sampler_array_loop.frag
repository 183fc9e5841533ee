#version 100
// A WebGL 1 blend of four layers: GLSL ES 1.00 indexes a sampler array with a loop index.
precision mediump float;
varying vec2 vUv;
uniform sampler2D uLayer[4];
uniform float uWeight[4];
void main() {
    vec4 sum = vec4(0.0);
    for (int i = 0; i < 4; i++) {
        sum += texture2D(uLayer[i], vUv) * uWeight[i];
    }
    gl_FragColor = sum;
}
