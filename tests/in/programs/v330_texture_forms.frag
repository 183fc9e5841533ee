#version 330 core
// Sampler types WGSL lacks, each lowered to a 2D form: a rectangle texture and its shadow
// form (texel coordinates), a 1D shadow map, and 1D arrays (layers of rows).
uniform sampler2DRect uRect;
uniform sampler2DRectShadow uRectShadow;
uniform sampler1DShadow uShadow1D;
uniform sampler1DArray uRows;
uniform sampler1DArrayShadow uRowShadows;
uniform float uLayer;
in vec3 vWorld;
in vec3 vNormal;
in vec2 vUv;
out vec4 fragColor;

float rowShadow(sampler1DArrayShadow s, float x, float ref) {
    return texture(s, vec3(x, uLayer, ref));
}

void main() {
    vec2 texel = vUv * vec2(textureSize(uRect));
    vec4 rect = texture(uRect, texel) + texelFetch(uRect, ivec2(texel))
        + textureProj(uRect, vec3(texel, 1.0)) + textureOffset(uRect, texel, ivec2(1, 0))
        + textureGrad(uRect, texel, vec2(1.0, 0.0), vec2(0.0, 1.0));
    float rectLit = texture(uRectShadow, vec3(texel, vWorld.z));
    float lit1d = texture(uShadow1D, vec3(vUv.x, 0.0, vWorld.z))
        + textureProj(uShadow1D, vec4(vUv.x, 0.0, vWorld.z, 1.0))
        + textureLod(uShadow1D, vec3(vUv.x, 0.0, vWorld.z), 0.0)
        + textureOffset(uShadow1D, vec3(vUv.x, 0.0, vWorld.z), 1)
        + float(textureSize(uShadow1D, 0));
    vec4 row = texture(uRows, vec2(vUv.x, uLayer)) + textureLod(uRows, vec2(vUv.x, uLayer), 1.0)
        + texelFetch(uRows, ivec2(3, int(uLayer)), 0) + vec4(vec2(textureSize(uRows, 0)), 0.0, 0.0);
    float rowLit = rowShadow(uRowShadows, vUv.x, vWorld.z);
    fragColor = rect * rectLit + row * (lit1d + rowLit);
}
