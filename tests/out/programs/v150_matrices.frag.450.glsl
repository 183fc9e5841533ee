#version 450
layout(location = 0) out vec4 o;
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
    o = vec4((mat2(m2[0].xy, m2[1].xy))[0], (mat2(m2[0].xy, m2[1].xy))[1]);
}
