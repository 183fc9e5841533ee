#version 300 es

out highp vec4 oColor;

void main()
{
	oColor = vec4( 0 );
}