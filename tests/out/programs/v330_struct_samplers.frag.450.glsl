#version 450
struct Material {

    vec3 tint;
    float shininess;
};
struct Detail {
    float scale;

    float strength;
    vec2 offset;
};
struct glint_std140_Detail {
    float scale;
    float strength;
    vec2 offset;
};
Detail glint_load_Detail(glint_std140_Detail v) {
    Detail r;
    r.scale = v.scale;
    r.strength = v.strength;
    r.offset = v.offset;
    return r;
}
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uModel;
    mat4 uViewProjection;
    Material material;
    glint_std140_Detail detailA;
    glint_std140_Detail detailB;
    vec3 uViewPos;
    vec3 uLightPos;
};
layout(set = 0, binding = 1) uniform texture2D material__diffuse;
layout(set = 0, binding = 2) uniform sampler material__diffuse_sampler;
layout(set = 0, binding = 3) uniform texture2D material__specular;
layout(set = 0, binding = 4) uniform sampler material__specular_sampler;
layout(set = 0, binding = 5) uniform texture2D material__emission;
layout(set = 0, binding = 6) uniform sampler material__emission_sampler;
layout(set = 0, binding = 7) uniform texture2D detailA__map;
layout(set = 0, binding = 8) uniform sampler detailA__map_sampler;
layout(set = 0, binding = 9) uniform texture2D detailB__map;
layout(set = 0, binding = 10) uniform sampler detailB__map_sampler;
layout(location = 0) in vec3 vWorld;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUv;
layout(location = 0) out vec4 fragColor;
vec3 detail(Detail d , texture2D d__map, sampler d__map_sampler) {
    return vec3(d.strength * d.scale) + vec3(d.offset, 0.0);
}

void main() {
    vec3 n = normalize(vNormal);
    vec3 l = normalize(uLightPos - vWorld);
    vec3 v = normalize(uViewPos - vWorld);
    vec3 h = normalize(l + v);
    vec3 base = texture(sampler2D(material__diffuse, material__diffuse_sampler), vUv).rgb * material.tint;
    float s = pow(max(dot(n, h), 0.0), material.shininess);
    vec3 spec = texture(sampler2D(material__specular, material__specular_sampler), vUv).rgb * s;
    vec3 glow = texture(sampler2D(material__emission, material__emission_sampler), vUv).rgb;
    vec3 d = texture(sampler2D(detailA__map, detailA__map_sampler), vUv * (glint_load_Detail(detailA)).scale).rgb * (glint_load_Detail(detailA)).strength
        + texture(sampler2D(detailB__map, detailB__map_sampler), vUv * (glint_load_Detail(detailB)).scale + (glint_load_Detail(detailB)).offset).rgb * (glint_load_Detail(detailB)).strength;
    fragColor = vec4(base * max(dot(n, l), 0.0) + spec + glow + d * 0.1, 1.0);
}
