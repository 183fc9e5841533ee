#version 400 core

out vec4 Color;

void main()
{
	Color = vec4(1.0);
}
