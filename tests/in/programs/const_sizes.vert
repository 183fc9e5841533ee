#version 150
const int N = 3;
const int M = N * 2 - 1;
in vec4 p;
uniform vec4 taps[M];
uniform float kernel[N + 1];
void main() {
    vec4 s = vec4(0.0);
    for (int i = 0; i < M; i++) s += taps[i];
    gl_Position = p + s * kernel[N];
}
