#version 150
in vec4 p;
uniform float a = 1.5, b, c = 2.0;
uniform vec3 dir = vec3(0.0, 1.0, 0.0);
uniform int count = 3;
void main() {
    gl_Position = p * (a + b + c) + vec4(dir * float(count), 0.0);
}
