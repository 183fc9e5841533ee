#version 150

in Shading {
    vec4 color;
} fs_in;

out vec4 fragColor;

void main()
{
    fragColor = fs_in.color;
}
