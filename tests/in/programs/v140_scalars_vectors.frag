#version 140
out vec4 color;
uniform vec3 v3;
uniform bool b;
uniform float extra;
void main() {
    color = b ? vec4(v3, extra) : vec4(0.0);
}
