#version 150
uniform vec4 tint = vec4(1.0, 0.5, 0.25, 1.0);
void main() {
    gl_FragColor = tint;
}
