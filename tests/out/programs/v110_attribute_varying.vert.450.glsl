#version 450
layout(location = 0) in vec4 aPosition;
layout(location = 1) in vec3 aColor;
layout(location = 0) out vec3 vColor;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uMVP;
    float uAlpha;
};
void main() {
    vColor = aColor;
    gl_Position = uMVP * aPosition;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
