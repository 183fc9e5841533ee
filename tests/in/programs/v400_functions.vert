#version 400
in vec3 position;
out vec3 world;
uniform mat4 model;
uniform mat4 viewProj;
void transform(in vec3 p, out vec4 w) { w = model * vec4(p, 1.0); }
void main() {
    vec4 w;
    transform(position, w);
    world = w.xyz;
    gl_Position = viewProj * w;
}
