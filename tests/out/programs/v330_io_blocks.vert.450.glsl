#version 450
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 model;
    mat4 viewProjection;
    vec3 lightDir;
};
layout(location = 0) out vec3 VS_OUT__normal;
layout(location = 1) flat out int VS_OUT__id;
layout(location = 2) out vec2 VS_OUT__uv[2];
void main()
{
    VS_OUT__normal = mat3(model) * aNormal;
    VS_OUT__id = int(gl_VertexIndex);
    VS_OUT__uv[0] = aPos.xy;
    VS_OUT__uv[1] = aPos.yz;
    gl_Position = viewProjection * model * vec4(aPos, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
