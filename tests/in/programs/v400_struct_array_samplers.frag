#version 400 core
// Lights that each carry their own shadow map: an array of structs with a sampler member,
// read in a loop over the lights.
#define NR_LIGHTS 2
struct Light {
    vec3 position;
    vec3 color;
    sampler2DShadow shadowMap;
    mat4 lightSpace;
};
uniform Light lights[NR_LIGHTS];
uniform vec3 uAmbient;
in vec3 vWorld;
in vec3 vNormal;
out vec4 fragColor;

float visibility(int i) {
    vec4 p = lights[i].lightSpace * vec4(vWorld, 1.0);
    vec3 q = p.xyz / p.w * 0.5 + 0.5;
    return texture(lights[i].shadowMap, q);
}

void main() {
    vec3 n = normalize(vNormal);
    vec3 c = uAmbient;
    for (int i = 0; i < NR_LIGHTS; i++) {
        vec3 l = normalize(lights[i].position - vWorld);
        c += lights[i].color * max(dot(n, l), 0.0) * visibility(i);
    }
    fragColor = vec4(c, 1.0);
}
