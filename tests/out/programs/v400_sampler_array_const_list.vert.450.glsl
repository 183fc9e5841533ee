#version 450
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uMvp;
};
layout(location = 0) out vec2 vUv;
layout(location = 1) out vec3 vWorld;
void main() {
    vUv = aUv;
    vWorld = aPos;
    gl_Position = uMvp * vec4(aPos, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
