#version 330 core
// An output interface block with an instance name, as learnopengl-style shaders write them:
// a matrix-transformed normal, a flat integer and an array member.
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
uniform mat4 model;
uniform mat4 viewProjection;

out VS_OUT {
    vec3 normal;
    flat int id;
    vec2 uv[2];
} vs_out;

void main()
{
    vs_out.normal = mat3(model) * aNormal;
    vs_out.id = gl_VertexID;
    vs_out.uv[0] = aPos.xy;
    vs_out.uv[1] = aPos.yz;
    gl_Position = viewProjection * model * vec4(aPos, 1.0);
}
