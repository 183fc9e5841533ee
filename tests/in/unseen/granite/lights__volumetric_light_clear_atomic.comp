#version 450
layout(local_size_x = 1) in;

layout(set = 0, binding = 0) writeonly buffer SSBO
{
    uvec4 c;
};

void main()
{
    c = uvec4(0, 1, 1, 0);
}