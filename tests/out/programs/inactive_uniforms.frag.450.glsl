#version 450
layout(location = 0) out vec4 fragColor;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 used;
    vec4 unusedVert;
    float unusedScale;
    vec3 unusedFrag;
};
void main() { fragColor = vec4(1.0); }
