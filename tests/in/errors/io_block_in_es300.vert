#version 300 es
in vec3 aPos;
out VS_OUT {
    vec3 normal;
} vs_out;
void main()
{
    vs_out.normal = aPos;
    gl_Position = vec4(aPos, 1.0);
}
