#version 150
in vec4 vPosition;
in vec3 vFaceNormal;
flat out vec4 color;
uniform mat4 ModelViewProjection;
uniform vec3 LightDir;
uniform vec4 DiffuseProduct;
void main() {
    color = max(dot(normalize(vFaceNormal), LightDir), 0.0) * DiffuseProduct;
    gl_Position = ModelViewProjection * vPosition;
}
