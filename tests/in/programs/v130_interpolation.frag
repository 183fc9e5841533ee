#version 130
flat in int vMaterial;
noperspective in vec2 vScreen;
smooth in vec3 vNormal;
in float vDepth;
out vec4 fragColor;
uniform vec4 palette[4];
void main() {
    fragColor = palette[vMaterial] * max(vNormal.z, 0.0) + vec4(vScreen, vDepth, 0.0);
}
