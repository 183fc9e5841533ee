#version 450
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec3 normal;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
};
void main() { normal = inNormal; gl_Position = mvp * vec4(position, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
