#version 450
layout(location = 0) in float height;
layout(location = 0) out vec4 color;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    int octaves;
    float persistence;
    vec4 low;
    vec4 high;
};
void main() {
    switch (int(height * 3.0)) {
        case 0: color = low; break;
        case 1: color = mix(low, high, 0.5); break;
        default: color = high; break;
    }
    if (height < 0.0) discard;
}
