#version 450
layout(location = 0) in vec3 world;
layout(location = 0) out vec4 color;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 model;
    mat4 viewProj;
    vec3 eye;
};
float fresnel(vec3 v, vec3 n, float power) { return pow(1.0 - max(dot(v, n), 0.0), power); }
void main() {
    vec3 v = normalize(eye - world);
    color = vec4(vec3(fresnel(v, vec3(0.0, 1.0, 0.0), 5.0)), 1.0);
}
