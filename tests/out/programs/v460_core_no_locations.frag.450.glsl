#version 450
layout(location = 0) in vec3 fragColor;
layout(location = 0) out vec4 outColor;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
    float gamma;
};
void main() {
    outColor = vec4(pow(fragColor, vec3(1.0 / gamma)), 1.0);
}
