#version 150
in vec4 vPosition;
in vec3 vNormal;
out vec4 color;
uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
uniform mat4 ModelView;
uniform mat4 Projection;
uniform vec4 LightPosition;
uniform vec3 SpotDirection;
uniform float SpotCutoff;
uniform float SpotExponent;
uniform float Shininess;
void main() {
    vec3 pos = (ModelView * vPosition).xyz;
    vec3 L = normalize(LightPosition.xyz - pos);
    vec3 E = normalize(-pos);
    vec3 H = normalize(L + E);
    vec3 N = normalize(ModelView * vec4(vNormal, 0.0)).xyz;
    float cosPhi = dot(-L, normalize(SpotDirection));
    float spot = cosPhi >= cos(SpotCutoff) ? pow(max(cosPhi, 0.0), SpotExponent) : 0.0;
    vec4 diffuse = max(dot(L, N), 0.0) * DiffuseProduct;
    vec4 specular = pow(max(dot(N, H), 0.0), Shininess) * SpecularProduct;
    if (dot(L, N) < 0.0) specular = vec4(0.0);
    gl_Position = Projection * ModelView * vPosition;
    color = AmbientProduct + spot * (diffuse + specular);
    color.a = 1.0;
}
