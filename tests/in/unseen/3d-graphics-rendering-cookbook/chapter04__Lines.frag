//
#version 460

layout(location = 0) in vec4 lineColor;

layout(location = 0) out vec4 outColor;

void main()
{
	outColor = lineColor;
};
