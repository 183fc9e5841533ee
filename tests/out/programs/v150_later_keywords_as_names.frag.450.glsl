#version 450
layout(location = 0) in vec4 glint_sample;
layout(location = 0) out vec4 c;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float glint_patch;
};
void main() {
    vec3 glint_buffer[3];
    glint_buffer[0] = glint_sample.xyz;
    float glint_precise = glint_patch * 2.0;
    c = vec4(glint_buffer[0] * glint_precise, 1.0);
}
