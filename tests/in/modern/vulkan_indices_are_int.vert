#version 450
// gl_VertexIndex and gl_InstanceIndex are `int` (GL_KHR_vulkan_glsl), stored and computed with
// as ints: naga's front end declares them `uint`.
layout(location = 0) in vec3 position;
layout(location = 0) flat out int instance;
layout(location = 1) out float shade;
void main() {
    instance = gl_InstanceIndex;
    int corner = gl_VertexIndex % 3 - 1;
    shade = float(corner);
    gl_Position = vec4(position, 1.0);
}
