#version 450
layout(std140, set = 0, binding = 0) uniform Skin {
    mat4 bones[2];
    vec4 weights[3];
    uint enabled;
    vec4 uvRotation[2];
    vec4 uvOffsets[2];
} skin;
float glint_at_Skin_weights(int i) {
    return skin.weights[i].x;
}
vec2 glint_at_Skin_uvOffsets(int i) {
    return skin.uvOffsets[i].xy;
}
layout(location = 0) in vec4 position;
layout(location = 1) in vec2 uv;
layout(location = 0) out vec2 vUv;
void main() {
    float w = glint_at_Skin_weights(int(0)) + glint_at_Skin_weights(int(2));
    vec4 p = ((skin.enabled != 0u)) ? skin.bones[1] * position * w : position;
    vUv = (mat2(skin.uvRotation[0].xy, skin.uvRotation[1].xy)) * uv + glint_at_Skin_uvOffsets(int(1));
    gl_Position = p;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
