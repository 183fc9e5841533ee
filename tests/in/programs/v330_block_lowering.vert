#version 330
layout(std140) uniform Skin {
    mat4 bones[2];
    float weights[3];
    bool enabled;
    mat2 uvRotation;
    vec2 uvOffsets[2];
} skin;
in vec4 position;
in vec2 uv;
out vec2 vUv;
void main() {
    float w = skin.weights[0] + skin.weights[2];
    vec4 p = skin.enabled ? skin.bones[1] * position * w : position;
    vUv = skin.uvRotation * uv + skin.uvOffsets[1];
    gl_Position = p;
}
