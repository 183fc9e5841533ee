#version 150
in vec4 p;
uniform mat2 m2;
uniform mat3 m3;
uniform mat4 m4;
uniform mat2x3 m23;
uniform mat3x2 m32;
uniform mat4x2 m42;
uniform mat2x4 m24;
uniform mat3x4 m34;
void main() {
    vec2 a = m2 * p.xy + m32 * p.xyz + m42 * p;
    vec3 b = m3 * p.xyz + m23 * p.xy;
    vec4 c = m4 * p + m24 * a + m34 * b;
    gl_Position = c + vec4(m2[1], m32[2]);
}
