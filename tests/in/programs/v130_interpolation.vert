#version 130
in vec4 position;
in int material;
flat out int vMaterial;
noperspective out vec2 vScreen;
smooth out vec3 vNormal;
out float vDepth;
uniform mat4 mvp;
void main() {
    gl_Position = mvp * position;
    vMaterial = material;
    vScreen = gl_Position.xy / gl_Position.w;
    vNormal = normalize(position.xyz);
    vDepth = gl_Position.z;
}
