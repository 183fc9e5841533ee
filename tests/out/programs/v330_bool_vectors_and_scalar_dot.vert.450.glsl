#version 450
layout(location = 0) in vec3 position;
layout(location = 0) out float height;
void main() {
    height = position.y;
    gl_Position = vec4(position, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
