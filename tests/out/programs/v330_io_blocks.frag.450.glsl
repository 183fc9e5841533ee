#version 450
layout(location = 0) in vec3 VS_OUT__normal;
layout(location = 1) flat in int VS_OUT__id;
layout(location = 2) in vec2 VS_OUT__uv[2];
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 model;
    mat4 viewProjection;
    vec3 lightDir;
};
layout(location = 0) out vec4 FragColor;
void main()
{
    vec3 normal = normalize(VS_OUT__normal);
    float d = max(dot(normal, -lightDir), 0.0);
    FragColor = vec4(vec3(d) + vec3(VS_OUT__uv[1], 0.0), float(VS_OUT__id & 1));
}
