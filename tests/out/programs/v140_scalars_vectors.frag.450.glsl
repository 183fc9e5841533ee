#version 450
layout(location = 0) out vec4 color;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float f;
    int i;
    uint u;
    uint b;
    vec2 v2;
    vec3 v3;
    vec4 v4;
    ivec2 iv2;
    ivec3 iv3;
    uvec4 uv4;
    uvec2 bv2;
    uvec3 bv3;
    float extra;
};
void main() {
    color = ((b != 0u)) ? vec4(v3, extra) : vec4(0.0);
}
