#version 400 core

#define FRAG_RED		0
#define FRAG_GREEN		1
#define FRAG_BLUE		2
#define FRAG_ALPHA		3

precision highp float;
precision highp int;
layout(std140, column_major) uniform;

uniform sampler2D Diffuse;

in vert
{
	vec2 Texcoord;
} In;

layout(location = FRAG_RED) out float Red;
layout(location = FRAG_GREEN) out float Green;
layout(location = FRAG_BLUE) out float Blue;

void main()
{
	vec4 Color = texture(Diffuse, In.Texcoord);
	Red = Color.r;
	Green = Color.g;
	Blue = Color.b;
}
