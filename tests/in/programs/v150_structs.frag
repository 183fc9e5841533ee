#version 150
struct Material { vec4 ambient; vec4 diffuse; vec4 specular; float shininess; };
in vec4 c;
uniform Material material;
void main() {
    gl_FragColor = c + material.specular;
}
