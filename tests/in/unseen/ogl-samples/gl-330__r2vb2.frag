#version 330 core

in vec4 VertColor;
out vec4 FragColor;

void main()
{
	FragColor = VertColor;
}
