#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec4 col;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float scale;
    uint invert;
};
void main() {
    
    vec4 c = col;
    if (((invert != 0u))) c = vec4(1.0) - c;
    fragColor = c;
}
