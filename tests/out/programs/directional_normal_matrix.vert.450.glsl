#version 450
layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 0) out vec4 color;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 AmbientProduct;
    vec4 DiffuseProduct;
    vec4 SpecularProduct;
    mat4 ModelView;
    mat3 NormalMatrix;
    mat4 Projection;
    vec4 LightPosition;
    float Shininess;
};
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
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
