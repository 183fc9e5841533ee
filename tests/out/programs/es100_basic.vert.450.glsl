#version 450
layout(location = 0) in vec4 a_position;
layout(location = 1) in vec2 a_texcoord;
layout(location = 0) out vec2 v_texcoord;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 u_matrix;
    vec4 u_color;
};
void main() {
    gl_Position = u_matrix * a_position;
    v_texcoord = a_texcoord;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
