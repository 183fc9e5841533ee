#version 150

in vec4 a_vertex;

void main(void)
{
	gl_Position = a_vertex;
}
