#version 450
layout(location = 0) in vec3 p;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float f;
    int i;
    uint u;
    uint b;
    vec2 v2;
    vec3 v3;
    vec4 v4;
    ivec2 iv2;
    ivec3 iv3;
    uvec4 uv4;
    uvec2 bv2;
    uvec3 bv3;
    float extra;
};
void main() {
    float s = f + float(i) + float(u) + (((b != 0u)) ? 1.0 : 0.0) + v2.x + v3.y + v4.z;
    s += float(iv2.x + iv3.z) + float(uv4.w);
    if ((notEqual(bv2, uvec2(0u))).y || any((notEqual(bv3, uvec3(0u))))) s += 1.0;
    gl_Position = vec4(p * s, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
