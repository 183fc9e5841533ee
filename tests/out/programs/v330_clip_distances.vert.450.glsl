#version 450
layout(location = 0) in vec3 aPos;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uModel;
    mat4 uViewProjection;
    vec4 uPlanes[2];
};
layout(location = 0) out vec3 vWorld;
void main() {
    vec4 world = uModel * vec4(aPos, 1.0);
    vWorld = world.xyz;
    for (int i = 0; i < 2; i++) {
        gl_ClipDistance[i] = dot(world, uPlanes[i]);
    }
    gl_Position = uViewProjection * world;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
