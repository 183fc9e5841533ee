#version 450
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 texcoord;
layout(location = 0) out vec2 v_uv;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
    float height;
    vec3 lightColor;
};
void main() {
    float h = height * texcoord.x;
    v_uv = texcoord;
    gl_Position = mvp * vec4(position + vec3(0.0, h, 0.0), 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
