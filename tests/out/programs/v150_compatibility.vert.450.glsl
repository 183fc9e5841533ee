#version 450
layout(location = 0) in vec4 p;
layout(location = 0) out vec4 c;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 col;
};
void main() { c = col; gl_Position = p;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
