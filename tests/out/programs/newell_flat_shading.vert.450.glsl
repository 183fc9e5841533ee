#version 450
layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec3 vFaceNormal;
layout(location = 0) flat out vec4 color;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 ModelViewProjection;
    vec3 LightDir;
    vec4 DiffuseProduct;
};
void main() {
    color = max(dot(normalize(vFaceNormal), LightDir), 0.0) * DiffuseProduct;
    gl_Position = ModelViewProjection * vPosition;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
