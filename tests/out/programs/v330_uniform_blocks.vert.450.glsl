#version 450
layout(std140, set = 0, binding = 1) uniform Matrices {
    mat4 projection;
    mat4 view;
};
layout(std140, set = 0, binding = 2) uniform Object { mat4 model; vec4 tint; } object;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float time;
};
layout(location = 0) in vec3 position;
layout(location = 0) out vec4 vTint;
void main() {
    vTint = object.tint * time;
    gl_Position = projection * view * object.model * vec4(position, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
