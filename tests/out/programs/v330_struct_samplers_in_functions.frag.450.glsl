#version 450
struct Material {

    float shininess;
};
struct Layer {

    vec2 scale;
};
struct glint_std140_Material {
    float shininess;
    float glint_pad0; float glint_pad1; float glint_pad2; 
};
Material glint_load_Material(glint_std140_Material v) {
    Material r;
    r.shininess = v.shininess;
    return r;
}
struct glint_std140_Layer {
    vec2 scale;
    float glint_pad0; float glint_pad1; 
};
Layer glint_load_Layer(glint_std140_Layer v) {
    Layer r;
    r.scale = v.scale;
    return r;
}
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uModel;
    mat4 uViewProjection;
    glint_std140_Material material;
    glint_std140_Layer layers[2];
    vec3 uLightPos;
    vec3 uViewPos;
};
Layer glint_at_layers(int i) {
    return glint_load_Layer(layers[i]);
}
layout(set = 0, binding = 1) uniform texture2D material__diffuse;
layout(set = 0, binding = 2) uniform sampler material__diffuse_sampler;
layout(set = 0, binding = 3) uniform texture2D material__specular;
layout(set = 0, binding = 4) uniform sampler material__specular_sampler;
layout(set = 0, binding = 5) uniform texture2D layers__albedo__0;
layout(set = 0, binding = 6) uniform sampler layers__albedo__0_sampler;
layout(set = 0, binding = 7) uniform texture2D layers__albedo__1;
layout(set = 0, binding = 8) uniform sampler layers__albedo__1_sampler;
layout(location = 0) in vec3 vWorld;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUv;
layout(location = 0) out vec4 fragColor;
vec3 specularOf(Material m , texture2D m__diffuse, sampler m__diffuse_sampler , texture2D m__specular, sampler m__specular_sampler, vec3 n, vec3 h) {
    return texture(sampler2D(m__specular, m__specular_sampler), vUv).rgb * pow(max(dot(n, h), 0.0), m.shininess);
}

vec3 shade(Material m , texture2D m__diffuse, sampler m__diffuse_sampler , texture2D m__specular, sampler m__specular_sampler, vec3 n, vec3 l, vec3 v) {
    vec3 h = normalize(l + v);
    return texture(sampler2D(m__diffuse, m__diffuse_sampler), vUv).rgb * max(dot(n, l), 0.0) + specularOf(m ,m__diffuse, m__diffuse_sampler ,m__specular, m__specular_sampler, n, h);
}

vec3 layer(Layer x , texture2D x__albedo, sampler x__albedo_sampler) {
    return texture(sampler2D(x__albedo, x__albedo_sampler), vUv * x.scale).rgb;
}

void main() {
    vec3 n = normalize(vNormal);
    vec3 l = normalize(uLightPos - vWorld);
    vec3 v = normalize(uViewPos - vWorld);
    vec3 c = shade((glint_load_Material(material)) ,material__diffuse, material__diffuse_sampler ,material__specular, material__specular_sampler, n, l, v) + layer(glint_at_layers(int(0)) ,layers__albedo__0, layers__albedo__0_sampler) * 0.5 + layer(glint_at_layers(int(1)) ,layers__albedo__1, layers__albedo__1_sampler) * 0.25;
    fragColor = vec4(c, 1.0);
}
