#version 150
out vec4 o;
void main() {
    o = shade(vec3(1.0));
}
