#version 450
layout(location = 0) flat in int vMaterial;
layout(location = 1) noperspective in vec2 vScreen;
layout(location = 2) smooth in vec3 vNormal;
layout(location = 3) in float vDepth;
layout(location = 0) out vec4 fragColor;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
    vec4 palette[4];
};
void main() {
    fragColor = palette[vMaterial] * max(vNormal.z, 0.0) + vec4(vScreen, vDepth, 0.0);
}
