#version 450
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUV;
layout(location = 0) out vec2 uv;
layout(location = 1) out vec3 viewDir;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
    vec3 eye;
    float heightScale;
};
void main() {
    uv = aUV;
    viewDir = normalize(eye - aPos);
    gl_Position = mvp * vec4(aPos, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
