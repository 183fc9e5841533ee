#version 450
const int LAYERS = 2;
layout(location = 0) in vec2 vUv;
layout(location = 1) in vec3 vWorld;
layout(set = 0, binding = 1) uniform texture2D uShadow__0;
layout(set = 0, binding = 2) uniform samplerShadow uShadow__0_sampler;
layout(set = 0, binding = 3) uniform texture2D uShadow__1;
layout(set = 0, binding = 4) uniform samplerShadow uShadow__1_sampler;
layout(set = 0, binding = 5) uniform texture2D uShadow__2;
layout(set = 0, binding = 6) uniform samplerShadow uShadow__2_sampler;
layout(set = 0, binding = 7) uniform texture2D uLayers__0;
layout(set = 0, binding = 8) uniform sampler uLayers__0_sampler;
layout(set = 0, binding = 9) uniform texture2D uLayers__1;
layout(set = 0, binding = 10) uniform sampler uLayers__1_sampler;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uMvp;
    mat4 uLightSpace[3];
    vec4 uSplits[3];
    float uBlend;
};
float glint_at_uSplits(int i) {
    return uSplits[i].x;
}
layout(location = 0) out vec4 fragColor;
float shadow(int cascade) {
    vec4 p = uLightSpace[cascade] * vec4(vWorld, 1.0);
    vec3 q = p.xyz / p.w * 0.5 + 0.5;
    return ( int (cascade ) == 0 ? texture( sampler2DShadow(uShadow__0, uShadow__0_sampler), q) : int (cascade ) == 1 ? texture( sampler2DShadow(uShadow__1, uShadow__1_sampler), q) : texture( sampler2DShadow(uShadow__2, uShadow__2_sampler), q) ) ;
}

void main() {
    float lit = 1.0;
    for (int i = 0; i < 3; i++) {
        if (vWorld.z < glint_at_uSplits(int(i))) {
            lit = shadow(i);
            break;
        }
    }
    vec4 base = mix(texture(sampler2D(uLayers__0, uLayers__0_sampler), vUv), texture(sampler2D(uLayers__1, uLayers__1_sampler), vUv * 2.0), uBlend);
    fragColor = vec4(base.rgb * lit, base.a);
}
