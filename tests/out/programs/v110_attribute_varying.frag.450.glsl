#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec3 vColor;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uMVP;
    float uAlpha;
};
void main() {
    fragColor = vec4(vColor, uAlpha);
}
