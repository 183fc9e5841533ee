
precision highp float;

uniform vec4 mouseColor;

void main()
{
	gl_FragColor = mouseColor;
}
