#version 450
layout(location = 0) in vec3 fN;
layout(location = 1) in vec3 fPos;
layout(location = 2) in vec2 fUV;
layout(location = 0) out vec4 fragColor;
layout(set = 0, binding = 1) uniform texture2D diffuseTex;
layout(set = 0, binding = 2) uniform sampler diffuseTex_sampler;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 ModelView;
    mat4 Projection;
    vec4 LightPosition;
    vec4 AmbientProduct;
    vec4 SpecularProduct;
    float Shininess;
};
void main() {
    vec3 N = normalize(fN);
    vec3 L = normalize(LightPosition.xyz - fPos);
    vec3 E = normalize(-fPos);
    vec3 H = normalize(L + E);
    vec4 kd = texture(sampler2D(diffuseTex, diffuseTex_sampler), fUV);
    float nl = max(dot(N, L), 0.0);
    float s = nl > 0.0 ? pow(max(dot(N, H), 0.0), Shininess) : 0.0;
    fragColor = AmbientProduct * kd + nl * kd + s * SpecularProduct;
}
