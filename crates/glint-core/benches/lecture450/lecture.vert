#version 450
// The lecture's per-vertex Blinn-Phong vertex shader, ported to Vulkan-style GLSL 450 by hand:
// explicit locations, one std140 block at set 0 binding 0, the GL depth remap at the end.
layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 0) out vec4 color;

layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
    mat4 ModelView;
    mat4 Projection;
    vec4 LightPosition;
    float Shininess;
};

void main()
{
    vec3 pos = (ModelView * vPosition).xyz;

    vec3 L = normalize(LightPosition.xyz - pos);
    vec3 E = normalize(-pos);
    vec3 H = normalize(L + E);

    vec3 N = normalize(ModelView * vec4(vNormal, 0.0)).xyz;

    vec4 ambient = AmbientProduct;

    float cos_theta = max(dot(L, N), 0.0);
    vec4 diffuse = cos_theta * DiffuseProduct;

    float cos_phi = pow(max(dot(N, H), 0.0), Shininess);
    vec4 specular = cos_phi * SpecularProduct;

    if (dot(L, N) < 0.0) specular = vec4(0.0, 0.0, 0.0, 1.0);

    gl_Position = Projection * ModelView * vPosition;
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;

    color = ambient + diffuse + specular;
    color.a = 1.0;
}
