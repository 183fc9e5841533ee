#version 450
struct Light {
    vec3 position;
    vec3 color;

    mat4 lightSpace;
};
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uModel;
    mat4 uViewProjection;
    Light lights[2];
    vec3 uAmbient;
};
layout(set = 0, binding = 1) uniform texture2D lights__shadowMap__0;
layout(set = 0, binding = 2) uniform samplerShadow lights__shadowMap__0_sampler;
layout(set = 0, binding = 3) uniform texture2D lights__shadowMap__1;
layout(set = 0, binding = 4) uniform samplerShadow lights__shadowMap__1_sampler;
layout(location = 0) in vec3 vWorld;
layout(location = 1) in vec3 vNormal;
layout(location = 0) out vec4 fragColor;
float visibility(int i) {
    vec4 p = lights[i].lightSpace * vec4(vWorld, 1.0);
    vec3 q = p.xyz / p.w * 0.5 + 0.5;
    return ( int (i ) == 0 ? texture( sampler2DShadow(lights__shadowMap__0, lights__shadowMap__0_sampler), q) : texture( sampler2DShadow(lights__shadowMap__1, lights__shadowMap__1_sampler), q) ) ;
}

void main() {
    vec3 n = normalize(vNormal);
    vec3 c = uAmbient;
    for (int i = 0; i < 2; i++) {
        vec3 l = normalize(lights[i].position - vWorld);
        c += lights[i].color * max(dot(n, l), 0.0) * visibility(i);
    }
    fragColor = vec4(c, 1.0);
}
