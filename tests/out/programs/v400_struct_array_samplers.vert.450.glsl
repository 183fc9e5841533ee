#version 450
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
struct Light {
    vec3 position;
    vec3 color;
    mat4 lightSpace;
};
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uModel;
    mat4 uViewProjection;
    Light lights[2];
    vec3 uAmbient;
};
layout(location = 0) out vec3 vWorld;
layout(location = 1) out vec3 vNormal;
void main() {
    vec4 world = uModel * vec4(aPos, 1.0);
    vWorld = world.xyz;
    vNormal = mat3(uModel) * aNormal;
    gl_Position = uViewProjection * world;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
