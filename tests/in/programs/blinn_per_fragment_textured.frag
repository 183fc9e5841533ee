#version 330
in vec3 fN;
in vec3 fPos;
in vec2 fUV;
out vec4 fragColor;
uniform sampler2D diffuseTex;
uniform vec4 LightPosition;
uniform vec4 AmbientProduct, SpecularProduct;
uniform float Shininess;
void main() {
    vec3 N = normalize(fN);
    vec3 L = normalize(LightPosition.xyz - fPos);
    vec3 E = normalize(-fPos);
    vec3 H = normalize(L + E);
    vec4 kd = texture(diffuseTex, fUV);
    float nl = max(dot(N, L), 0.0);
    float s = nl > 0.0 ? pow(max(dot(N, H), 0.0), Shininess) : 0.0;
    fragColor = AmbientProduct * kd + nl * kd + s * SpecularProduct;
}
