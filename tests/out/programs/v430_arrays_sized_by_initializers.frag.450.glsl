#version 450
layout(location = 0) in vec2 uv;
layout(location = 1) flat in int corner;
layout(location = 0) out vec4 color;
void main() {
    const float weights[3] = float[](0.25, 0.5, 0.25);
    color = vec4(uv, weights[corner], 1.0);
}
