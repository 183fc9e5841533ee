#version 150

out vec4 fragColor;

void main(void)
{
	fragColor = vec4(1.0, 1.0, 1.0, 1.0);
}
