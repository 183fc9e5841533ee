#version 450
layout(location = 0) in vec4 position;
layout(location = 1) in int material;
layout(location = 0) flat out int vMaterial;
layout(location = 1) noperspective out vec2 vScreen;
layout(location = 2) smooth out vec3 vNormal;
layout(location = 3) out float vDepth;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
    vec4 palette[4];
};
void main() {
    gl_Position = mvp * position;
    vMaterial = material;
    vScreen = gl_Position.xy / gl_Position.w;
    vNormal = normalize(position.xyz);
    vDepth = gl_Position.z;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
