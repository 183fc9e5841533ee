#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec3 fN;
layout(location = 2) in vec3 fL;
layout(location = 1) in vec3 fE;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 ModelView;
    vec4 LightPosition;
    mat4 Projection;
    vec4 AmbientProduct;
    vec4 DiffuseProduct;
    vec4 SpecularProduct;
    float Shininess;
};
void main() {
    vec3 N = normalize(fN);
    vec3 E = normalize(fE);
    vec3 L = normalize(fL);
    vec3 R = reflect(-L, N);
    vec4 ambient = AmbientProduct;
    float Kd = max(dot(L, N), 0.0);
    vec4 diffuse = Kd * DiffuseProduct;
    float Ks = pow(max(dot(R, E), 0.0), Shininess);
    vec4 specular = Ks * SpecularProduct;
    if (dot(L, N) < 0.0) specular = vec4(0.0, 0.0, 0.0, 1.0);
    fragColor = ambient + diffuse + specular;
    fragColor.a = 1.0;
}
