#version 450
layout(location = 0) out vec4 fragColor;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float a;
    vec3 b;
    mat4 m;
    vec2 onlyFrag;
    vec4 onlyFrag2;
};
void main() { fragColor = vec4(b, a) + vec4(onlyFrag, 0.0, 0.0) + onlyFrag2; }
