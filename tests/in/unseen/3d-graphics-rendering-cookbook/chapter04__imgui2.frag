// glsl_shader.frag, compiled with:
// # glslangValidator -V -x -o glsl_shader.frag.u32 glsl_shader.frag
#version 450 core
layout(location = 0) out vec4 fColor;
layout(set=0, binding=3) uniform sampler2D sTexture;
layout(location = 0) in struct { vec4 Color; vec2 UV; } In;
void main()
{
	fColor = In.Color * texture(sTexture, In.UV.st);      // full version
//	fColor = vec4(In.UV.st, 1, 1);                        // UV only
//	fColor = In.Color; // * texture(sTexture, In.UV.st);  // Color only
}
