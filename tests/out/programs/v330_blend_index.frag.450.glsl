#version 450
layout(location = 0, index = 0) out vec4 color;
layout(location = 0, index = 1) out vec4 coverage;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 tint;
};
void main() { color = tint; coverage = vec4(tint.a); }
