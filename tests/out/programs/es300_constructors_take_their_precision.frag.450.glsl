#version 450
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float k;
};
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
float twice( float x) { return x * 2.0; }
void main() {
    float x = k;
    color = vec4(uv, twice(x), 1.0) * vec4(0.5);
}
