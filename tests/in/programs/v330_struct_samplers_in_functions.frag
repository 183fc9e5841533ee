#version 330 core
// A material that holds its textures, passed whole to the functions that shade with it, and
// an array of such materials, one element passed: each function gets the samplers along.
struct Material {
    sampler2D diffuse;
    sampler2D specular;
    float shininess;
};
struct Layer {
    sampler2D albedo;
    vec2 scale;
};
uniform Material material;
uniform Layer layers[2];
uniform vec3 uLightPos;
uniform vec3 uViewPos;
in vec3 vWorld;
in vec3 vNormal;
in vec2 vUv;
out vec4 fragColor;

vec3 specularOf(Material m, vec3 n, vec3 h) {
    return texture(m.specular, vUv).rgb * pow(max(dot(n, h), 0.0), m.shininess);
}

vec3 shade(Material m, vec3 n, vec3 l, vec3 v) {
    vec3 h = normalize(l + v);
    return texture(m.diffuse, vUv).rgb * max(dot(n, l), 0.0) + specularOf(m, n, h);
}

vec3 layer(Layer x) {
    return texture(x.albedo, vUv * x.scale).rgb;
}

void main() {
    vec3 n = normalize(vNormal);
    vec3 l = normalize(uLightPos - vWorld);
    vec3 v = normalize(uViewPos - vWorld);
    vec3 c = shade(material, n, l, v) + layer(layers[0]) * 0.5 + layer(layers[1]) * 0.25;
    fragColor = vec4(c, 1.0);
}
