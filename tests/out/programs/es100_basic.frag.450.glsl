#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec2 v_texcoord;
layout(set = 0, binding = 1) uniform texture2D u_texture;
layout(set = 0, binding = 2) uniform sampler u_texture_sampler;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 u_matrix;
    vec4 u_color;
};
void main() {
    fragColor = texture(sampler2D(u_texture, u_texture_sampler), v_texcoord) * u_color;
}
