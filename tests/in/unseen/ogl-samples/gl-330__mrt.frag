#version 330 core

// Declare all the semantics
#define ATTR_POSITION	0
#define ATTR_COLOR		3
#define ATTR_TEXCOORD	4
#define VERT_POSITION	0
#define VERT_COLOR		3
#define VERT_TEXCOORD	4
#define VERT_INSTANCE	7
#define FRAG_COLOR		0
#define FRAG_RED		0
#define FRAG_GREEN		1
#define FRAG_BLUE		2
#define FRAG_ALPHA		3

precision highp float;
precision highp int;
layout(std140, column_major) uniform;

uniform sampler2D Diffuse;

in block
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
