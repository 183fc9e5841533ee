#version 330
layout(location = 2) in vec4 position;
in vec3 normal;
in vec2 uv;
layout(location = 0) in vec4 color;
out vec3 vNormal;
out vec2 vUv;
uniform mat4 mvp;
void main() {
    vNormal = normal;
    vUv = uv;
    gl_Position = mvp * position + color * 0.0;
}
