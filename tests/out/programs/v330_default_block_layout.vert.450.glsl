#version 450
layout(std140, set = 0, binding = 0) uniform Camera {
    mat4 viewProjection;
    vec3 eye;
    float exposure;
};
layout(location = 0) in vec3 position;
layout(location = 0) out vec3 toEye;
void main() {
    toEye = eye - position;
    gl_Position = viewProjection * vec4(position, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
