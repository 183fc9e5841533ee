#version 330 core
in VS_OUT {
    vec3 normal;
    vec2 uv;
} fs_in;
out vec4 FragColor;
void main()
{
    FragColor = vec4(fs_in.normal, fs_in.uv.x);
}
