#version 450
layout(location = 1) in vec4 tint;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;
void main() {
    fragColor = tint * vec4(uv, 0.0, 1.0);
}
