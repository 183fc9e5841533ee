#version 450
layout(location = 0) out vec4 color;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 tint;
};
void main() { color = tint; }
