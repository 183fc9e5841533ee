#version 450
float glint_PointSize = 1.0;
layout(location = 0) in vec4 p;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float size;
};
layout(location = 0) out vec4 c;
void main() {
    glint_PointSize = size * 2.0;
    c = vec4(glint_PointSize / 64.0);
    gl_Position = p;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
