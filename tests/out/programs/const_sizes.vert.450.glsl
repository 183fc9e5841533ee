#version 450
const int N = 3;
const int M = N * 2 - 1;
layout(location = 0) in vec4 p;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 taps[5];
    vec4 kernel[4];
};
float glint_at_kernel(int i) {
    return kernel[i].x;
}
void main() {
    vec4 s = vec4(0.0);
    for (int i = 0; i < M; i++) s += taps[i];
    gl_Position = p + s * glint_at_kernel(int(N));
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
