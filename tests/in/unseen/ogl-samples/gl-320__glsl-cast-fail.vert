#version 150 core

precision highp float;
precision highp int;
layout(std140, column_major) uniform;

#define COUNT 4

uniform transform
{
	mat4 MVP;
} Transform;

in vec2 Position;
in vec2 Texcoord;

out block
{
	vec2 Texcoord;
	vec4 Lumimance[COUNT];
} Out;

void main()
{
	lowp int Count = lowp int(COUNT); // This shader is invalid, lowp is not part of the type hence of the cast

	for(lowp int i = 0; i < Count; ++i)
		Out.Lumimance[i] = vec4(1.0) / vec4(COUNT);

	Out.Texcoord = Texcoord;
	gl_Position = Transform.MVP * vec4(Position, 0.0, 1.0);
}
