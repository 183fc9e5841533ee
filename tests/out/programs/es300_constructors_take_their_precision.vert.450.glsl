#version 450
layout(location = 0) in vec2 position;
layout(location = 0) out vec2 uv;
void main() {
    uv = position * 0.5 + vec2(0.5);
    gl_Position = vec4(position, 0.0, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
