#version 330 core
// GLSL compares structs member by member; WGSL and SPIR-V compare no struct whole.
struct S { float a; vec2 b; };
uniform S s1;
uniform S s2;
out vec4 c;
void main() {
    bool same = s1 == s2;
    c = vec4(same ? 1.0 : 0.0);
}
