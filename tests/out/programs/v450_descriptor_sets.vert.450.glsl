#version 450
layout(std140, set = 0, binding = 0) uniform Frame { mat4 viewProjection; vec4 lightDirection; } frame;
layout(std140, set = 2, binding = 0) uniform Object { mat4 model; } object;
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 0) out vec3 vNormal;
layout(location = 1) out vec2 vUv;
void main() {
    vNormal = mat3(object.model) * normal;
    vUv = uv;
    gl_Position = frame.viewProjection * object.model * vec4(position, 1.0);
}
