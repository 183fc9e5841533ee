#version 450
layout(location = 0) in vec4 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 0) out vec3 v_normal;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 u_worldViewProjection;
    mat4 u_world;
    vec3 u_reverseLightDirection;
    vec4 u_color;
};
void main() {
    gl_Position = u_worldViewProjection * a_position;
    v_normal = mat3(u_world) * a_normal;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
