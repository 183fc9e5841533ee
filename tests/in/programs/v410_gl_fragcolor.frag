#version 410
uniform vec2 resolution;
void main() {
    vec2 uv = gl_FragCoord.xy / resolution;
    gl_FragColor = gl_FrontFacing ? vec4(uv, 0.0, 1.0) : vec4(1.0);
}
