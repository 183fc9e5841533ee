#version 450
layout(location = 0) in vec3 inPos;
layout(location = 1) in vec3 inColor;
layout(location = 0) out vec3 fragColor;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
    float gamma;
};
void main() {
    fragColor = inColor;
    gl_Position = mvp * vec4(inPos, 1.0);
}
