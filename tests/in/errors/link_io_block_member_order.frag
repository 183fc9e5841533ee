#version 330 core
in VS_OUT {
    vec2 uv;
    vec3 normal;
} fs_in;
out vec4 FragColor;
void main()
{
    FragColor = vec4(fs_in.normal, fs_in.uv.x);
}
