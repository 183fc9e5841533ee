#version 330 core
in vec3 aPos;
out Light {
    vec3 color;
} light;
vec3 Light__color;
void main() {
    light.color = aPos;
    Light__color = aPos;
    gl_Position = vec4(aPos, 1.0);
}
