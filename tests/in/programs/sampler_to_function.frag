#version 120
varying vec2 uv;
uniform sampler2D base;
uniform sampler2D detail;
vec4 blur(sampler2D tex, vec2 at, float r);
vec4 sample3(sampler2D tex, vec2 at) {
    return blur(tex, at, 1.0) + texture2D(tex, at);
}
vec4 blur(sampler2D tex, vec2 at, float r) {
    return (texture2D(tex, at + vec2(r, 0.0)) + texture2D(tex, at - vec2(r, 0.0))) * 0.5;
}
void main() {
    gl_FragColor = sample3(base, uv) * sample3(detail, uv * 4.0);
}
