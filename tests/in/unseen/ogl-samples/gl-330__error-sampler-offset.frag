#version 330 core

precision highp int;

// Declare all the semantics
#define ATTR_POSITION	0
#define ATTR_COLOR		3
#define ATTR_TEXCOORD	4
#define FRAG_COLOR		0

uniform sampler2D Diffuse;
uniform ivec2 Offset;

in vert
{
	vec2 Texcoord;
} In;

layout(location = FRAG_COLOR, index = 0) out vec4 FragColor;

vec4 catmullRom(in vec4 A, in vec4 B, in vec4 C, in vec4 D, in float s)
{
	mat4 CatmullRom = mat4(
		vec4(-1, 2,-1, 0), 
		vec4( 3,-5, 0, 2),
		vec4(-3, 4, 1, 0),
		vec4( 1,-1, 0, 0));

	vec4 Expo = vec4(s * s * s, s * s, s, 1);

	return 0.5 * Expo * CatmullRom * mat4(
		A[0], B[0], C[0], D[0],
		A[1], B[1], C[1], D[1],
		A[2], B[2], C[2], D[2],
		A[3], B[3], C[3], D[3]);
}

vec4 textureCatmullrom(in sampler2D Sampler, in vec2 Texcoord, in vec2 Offset)
{
	vec4 Texel00 = textureOffset(Sampler, Texcoord + Offset, 0, ivec2(-1,-1));
	vec4 Texel10 = textureOffset(Sampler, Texcoord + Offset, 0, ivec2( 0,-1));
	vec4 Texel20 = textureOffset(Sampler, Texcoord + Offset, 0, ivec2( 1,-1));
	vec4 Texel30 = textureOffset(Sampler, Texcoord + Offset, 0, ivec2( 2,-1));

	vec4 Texel01 = textureOffset(Sampler, Texcoord + Offset, 0, ivec2(-1, 0));
	vec4 Texel11 = textureOffset(Sampler, Texcoord + Offset, 0, ivec2( 0, 0));
	vec4 Texel21 = textureOffset(Sampler, Texcoord + Offset, 0, ivec2( 1, 0));
	vec4 Texel31 = textureOffset(Sampler, Texcoord + Offset, 0, ivec2( 2, 0));

	vec4 Texel02 = textureOffset(Sampler, Texcoord + Offset, ivec2(-1, 1));
	vec4 Texel12 = textureOffset(Sampler, Texcoord + Offset, ivec2( 0, 1));
	vec4 Texel22 = textureOffset(Sampler, Texcoord + Offset, ivec2( 1, 1));
	vec4 Texel32 = textureOffset(Sampler, Texcoord + Offset, ivec2( 2, 1));

	vec4 Texel03 = textureOffset(Sampler, Texcoord + Offset, ivec2(-1, 2));
	vec4 Texel13 = textureOffset(Sampler, Texcoord + Offset, ivec2( 0, 2));
	vec4 Texel23 = textureOffset(Sampler, Texcoord + Offset, ivec2( 1, 2));
	vec4 Texel33 = textureOffset(Sampler, Texcoord + Offset, ivec2( 2, 2));

	vec2 SplineCoord = fract(textureSize(Sampler, 0) * Texcoord);

	vec4 Row0 = catmullRom(Texel00, Texel10, Texel20, Texel30, SplineCoord.x);
	vec4 Row1 = catmullRom(Texel01, Texel11, Texel21, Texel31, SplineCoord.x);
	vec4 Row2 = catmullRom(Texel02, Texel12, Texel22, Texel32, SplineCoord.x);
	vec4 Row3 = catmullRom(Texel03, Texel13, Texel23, Texel33, SplineCoord.x);

	return catmullRom(Row0, Row1, Row2, Row3, SplineCoord.y);
}

void main()
{
	ivec2 TextureSize = textureSize(Diffuse, 0);

	FragColor = textureCatmullrom(Diffuse, In.Texcoord, vec2(Offset) / vec2(TextureSize));
}

