#version 450
layout(std140, set = 0, binding = 0) uniform Camera {
    mat4 viewProjection;
    vec3 eye;
    float exposure;
};
layout(location = 0) in vec3 toEye;
layout(location = 0) out vec4 color;
void main() {
    color = vec4(normalize(toEye) * exp2(exposure), 1.0);
}
