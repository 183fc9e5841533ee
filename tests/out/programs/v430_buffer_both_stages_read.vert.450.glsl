#version 450
layout(std430, set = 0, binding = 0) buffer Palette { vec4 colors[4]; } palette;
layout(location = 0) in vec3 position;
layout(location = 0) out vec4 tint;
void main() {
    tint = palette.colors[int(gl_VertexIndex) % 4];
    gl_Position = vec4(position, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
