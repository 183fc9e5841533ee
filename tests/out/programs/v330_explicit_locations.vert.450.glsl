#version 450
layout(location = 2) in vec4 position;
layout(location = 1) in vec3 normal;
layout(location = 3) in vec2 uv;
layout(location = 0) in vec4 color;
layout(location = 0) out vec3 vNormal;
layout(location = 1) out vec2 vUv;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
};
void main() {
    vNormal = normal;
    vUv = uv;
    gl_Position = mvp * position + color * 0.0;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
