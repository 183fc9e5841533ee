#version 450
layout(location = 1) in vec2 vUv;
layout(location = 0) in vec3 vNormal;
layout(location = 1) out vec4 normalOut;
layout(location = 0) out vec4 colorOut;
void main() {
    colorOut = vec4(vUv, 0.0, 1.0);
    normalOut = vec4(vNormal, 0.0);
}
