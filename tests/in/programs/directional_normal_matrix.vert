#version 150
in vec4 vPosition;
in vec3 vNormal;
out vec4 color;
uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
uniform mat4 ModelView;
uniform mat3 NormalMatrix;
uniform mat4 Projection;
uniform vec4 LightPosition;
uniform float Shininess;
void main() {
    vec3 pos = (ModelView * vPosition).xyz;
    vec3 L = normalize(LightPosition.xyz - LightPosition.w * pos);
    vec3 E = normalize(-pos);
    vec3 H = normalize(L + E);
    vec3 N = normalize(NormalMatrix * vNormal);
    float nl = dot(L, N);
    vec4 specular = nl > 0.0 ? pow(max(dot(N, H), 0.0), Shininess) * SpecularProduct : vec4(0.0);
    gl_Position = Projection * ModelView * vPosition;
    color = AmbientProduct + max(nl, 0.0) * DiffuseProduct + specular;
    color.a = 1.0;
}
