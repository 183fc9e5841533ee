#version 150
uniform float Shininess;
void main() {
    Shininess = 2.0;
    gl_Position = vec4(Shininess);
}
