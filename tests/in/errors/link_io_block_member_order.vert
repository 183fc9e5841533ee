#version 330 core
in vec3 aPos;
out VS_OUT {
    vec3 normal;
    vec2 uv;
} vs_out;
void main()
{
    vs_out.normal = aPos;
    vs_out.uv = aPos.xy;
    gl_Position = vec4(aPos, 1.0);
}
