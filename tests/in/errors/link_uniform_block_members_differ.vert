#version 330
uniform Material { vec4 diffuse; float shininess; };
in vec3 position;
void main() { gl_Position = vec4(position, 1.0) * diffuse * shininess; }
