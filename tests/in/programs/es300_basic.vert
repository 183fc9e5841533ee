#version 300 es
in vec4 a_position;
in vec3 a_normal;
out vec3 v_normal;
uniform mat4 u_worldViewProjection;
uniform mat4 u_world;
void main() {
    gl_Position = u_worldViewProjection * a_position;
    v_normal = mat3(u_world) * a_normal;
}
