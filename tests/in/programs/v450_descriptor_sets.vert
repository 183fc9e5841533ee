#version 450
// A program in three descriptor sets, as engines split them (per frame, per material, per
// object): every target places each set's resources (MSL in one count a table, HLSL in the
// set's register space).
layout(set = 0, binding = 0) uniform Frame { mat4 viewProjection; vec4 lightDirection; } frame;
layout(set = 2, binding = 0) uniform Object { mat4 model; } object;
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
