#version 450
layout(location = 0) in vec3 pos;
layout(location = 0) out vec4 col;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float scale;
    uint invert;
};
void main() {
    vec4 p = vec4(pos * scale, 1.0);
    col = vec4(pos, 1.0);
    gl_Position = p;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
