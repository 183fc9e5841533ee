#version 330
uniform Material { vec4 diffuse; vec4 specular; };
out vec4 color;
void main() { color = diffuse + specular; }
