#version 140
in vec3 p;
uniform float f;
uniform int i;
uniform uint u;
uniform bool b;
uniform vec2 v2;
uniform vec3 v3;
uniform vec4 v4;
uniform ivec2 iv2;
uniform ivec3 iv3;
uniform uvec4 uv4;
uniform bvec2 bv2;
uniform bvec3 bv3;
void main() {
    float s = f + float(i) + float(u) + (b ? 1.0 : 0.0) + v2.x + v3.y + v4.z;
    s += float(iv2.x + iv3.z) + float(uv4.w);
    if (bv2.y || any(bv3)) s += 1.0;
    gl_Position = vec4(p * s, 1.0);
}
