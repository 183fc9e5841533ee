struct VertexData
{
	vec4 pos;
	vec4 tc;
	vec4 norm;
};
