#version 450
layout(location = 0) in vec3 position;
layout(location = 0) out vec3 world;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 model;
    mat4 viewProj;
    vec3 eye;
};
void transform(in vec3 p, out vec4 w) { w = model * vec4(p, 1.0); }
void main() {
    vec4 w;
    transform(position, w);
    world = w.xyz;
    gl_Position = viewProj * w;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
