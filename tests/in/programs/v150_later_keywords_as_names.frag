#version 150
// Words GLSL 400 and later reserve, which GLSL 150 leaves to users.
in vec4 sample;
out vec4 c;
uniform float patch;
void main() {
    vec3 buffer[3];
    buffer[0] = sample.xyz;
    float precise = patch * 2.0;
    c = vec4(buffer[0] * precise, 1.0);
}
