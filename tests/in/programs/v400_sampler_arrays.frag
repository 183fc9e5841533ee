#version 400 core
// Cascaded shadow maps and a layered material, as real renderers write them: an array of
// shadow samplers indexed in a loop, and an array of textures indexed with constants.
#define CASCADES 3
const int LAYERS = 2;
in vec2 vUv;
in vec3 vWorld;
uniform sampler2DShadow uShadow[CASCADES];
uniform sampler2D uLayers[LAYERS];
uniform mat4 uLightSpace[CASCADES];
uniform float uSplits[CASCADES];
uniform float uBlend;
out vec4 fragColor;

float shadow(int cascade) {
    vec4 p = uLightSpace[cascade] * vec4(vWorld, 1.0);
    vec3 q = p.xyz / p.w * 0.5 + 0.5;
    return texture(uShadow[cascade], q);
}

void main() {
    float lit = 1.0;
    for (int i = 0; i < CASCADES; i++) {
        if (vWorld.z < uSplits[i]) {
            lit = shadow(i);
            break;
        }
    }
    vec4 base = mix(texture(uLayers[0], vUv), texture(uLayers[LAYERS - 1], vUv * 2.0), uBlend);
    fragColor = vec4(base.rgb * lit, base.a);
}
