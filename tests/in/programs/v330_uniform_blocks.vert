#version 330
layout(std140) uniform Matrices {
    mat4 projection;
    mat4 view;
};
uniform Object { mat4 model; vec4 tint; } object;
uniform float time;
in vec3 position;
out vec4 vTint;
void main() {
    vTint = object.tint * time;
    gl_Position = projection * view * object.model * vec4(position, 1.0);
}
