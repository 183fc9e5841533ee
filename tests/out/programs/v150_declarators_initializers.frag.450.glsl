#version 450
layout(location = 0) out vec4 fragColor;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float a;
    float b;
    float c;
    vec3 dir;
    int count;
    vec4 tint;
};
void main() {
    fragColor = tint;
}
