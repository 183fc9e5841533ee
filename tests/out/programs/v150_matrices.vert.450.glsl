#version 450
layout(location = 0) in vec4 p;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 m2[2];
    mat3 m3;
    mat4 m4;
    mat2x3 m23;
    vec4 m32[3];
    vec4 m42[4];
    mat2x4 m24;
    mat3x4 m34;
};
void main() {
    vec2 a = (mat2(m2[0].xy, m2[1].xy)) * p.xy + (mat3x2(m32[0].xy, m32[1].xy, m32[2].xy)) * p.xyz + (mat4x2(m42[0].xy, m42[1].xy, m42[2].xy, m42[3].xy)) * p;
    vec3 b = m3 * p.xyz + m23 * p.xy;
    vec4 c = m4 * p + m24 * a + m34 * b;
    gl_Position = c + vec4((mat2(m2[0].xy, m2[1].xy))[1], (mat3x2(m32[0].xy, m32[1].xy, m32[2].xy))[2]);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
