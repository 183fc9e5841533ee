#version 330 core
// Clipping against user planes (a water surface's reflection pass, a section view): the
// redeclared gl_ClipDistance written in a loop.
layout(location = 0) in vec3 aPos;
uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform vec4 uPlanes[2];
out float gl_ClipDistance[2];
out vec3 vWorld;
void main() {
    vec4 world = uModel * vec4(aPos, 1.0);
    vWorld = world.xyz;
    for (int i = 0; i < 2; i++) {
        gl_ClipDistance[i] = dot(world, uPlanes[i]);
    }
    gl_Position = uViewProjection * world;
}
