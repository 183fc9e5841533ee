#version 330 core
// Structs that hold samplers, in the shapes where taking the samplers out moves the other
// members: samplers first (the vec3 goes from 16 to 0), a sampler between scalars, and two
// uniforms of one such struct.
struct Material {
    sampler2D diffuse;
    sampler2D specular;
    sampler2D emission;
    vec3 tint;
    float shininess;
};
struct Detail {
    float scale;
    sampler2D map;
    float strength;
    vec2 offset;
};
uniform Material material;
uniform Detail detailA;
uniform Detail detailB;
uniform vec3 uViewPos;
uniform vec3 uLightPos;
in vec3 vWorld;
in vec3 vNormal;
in vec2 vUv;
out vec4 fragColor;

vec3 detail(Detail d) {
    return vec3(d.strength * d.scale) + vec3(d.offset, 0.0);
}

void main() {
    vec3 n = normalize(vNormal);
    vec3 l = normalize(uLightPos - vWorld);
    vec3 v = normalize(uViewPos - vWorld);
    vec3 h = normalize(l + v);
    vec3 base = texture(material.diffuse, vUv).rgb * material.tint;
    float s = pow(max(dot(n, h), 0.0), material.shininess);
    vec3 spec = texture(material.specular, vUv).rgb * s;
    vec3 glow = texture(material.emission, vUv).rgb;
    vec3 d = texture(detailA.map, vUv * detailA.scale).rgb * detailA.strength
        + texture(detailB.map, vUv * detailB.scale + detailB.offset).rgb * detailB.strength;
    fragColor = vec4(base * max(dot(n, l), 0.0) + spec + glow + d * 0.1, 1.0);
}
