#version 450
struct S { float a; };
struct V2 { vec2 a; float b; };
struct Quad { float a, b, c, d; };
struct Nested { float f; S s; vec2 t; };
struct Outer { vec4 w; float g; Nested n; };
struct glint_std140_S {
    float a;
    float glint_pad0; float glint_pad1; float glint_pad2; 
};
S glint_load_S(glint_std140_S v) {
    S r;
    r.a = v.a;
    return r;
}
struct glint_std140_V2 {
    vec2 a;
    float b;
};
V2 glint_load_V2(glint_std140_V2 v) {
    V2 r;
    r.a = v.a;
    r.b = v.b;
    return r;
}
struct glint_std140_Quad {
    float a;
    float b;
    float c;
    float d;
};
Quad glint_load_Quad(glint_std140_Quad v) {
    Quad r;
    r.a = v.a;
    r.b = v.b;
    r.c = v.c;
    r.d = v.d;
    return r;
}
struct glint_std140_Nested {
    float f;
    float glint_pad0; float glint_pad1; float glint_pad2; glint_std140_S s;
    vec2 t;
    float glint_pad3; float glint_pad4; 
};
Nested glint_load_Nested(glint_std140_Nested v) {
    Nested r;
    r.f = v.f;
    r.s = glint_load_S(v.s);
    r.t = v.t;
    return r;
}
struct glint_std140_Outer {
    vec4 w;
    float g;
    float glint_pad0; float glint_pad1; float glint_pad2; glint_std140_Nested n;
};
Outer glint_load_Outer(glint_std140_Outer v) {
    Outer r;
    r.w = v.w;
    r.g = v.g;
    r.n = glint_load_Nested(v.n);
    return r;
}
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec3 v;
    float glint_pad0; glint_std140_S s;
    float x;
    float glint_pad1; float glint_pad2; float glint_pad3; glint_std140_V2 v2;
    float y;
    float glint_pad4; float glint_pad5; float glint_pad6; glint_std140_Quad q;
    glint_std140_S sa[3];
    float z;
    float glint_pad7; float glint_pad8; float glint_pad9; glint_std140_Nested nested;
    glint_std140_Outer outer;
    glint_std140_Nested na[2];
    int last;
    float gain;
    float glint_pad10; float glint_pad11; glint_std140_S fs;
};
S glint_at_sa(int i) {
    return glint_load_S(sa[i]);
}
Nested glint_at_na(int i) {
    return glint_load_Nested(na[i]);
}
layout(location = 0) in vec4 p;
layout(location = 0) out float o;
void main() {
    float sum = v.x + (glint_load_S(s)).a + x + (glint_load_V2(v2)).a.y + (glint_load_V2(v2)).b + y + (glint_load_Quad(q)).a + (glint_load_Quad(q)).d + z;
    for (int i = 0; i < 3; i++)
        sum += glint_at_sa(int(i)).a;
    S copy = (glint_load_Nested(nested)).s;
    sum += (glint_load_Nested(nested)).f + copy.a + (glint_load_Nested(nested)).t.x + (glint_load_Outer(outer)).w.z + (glint_load_Outer(outer)).g + (glint_load_Outer(outer)).n.s.a + (glint_load_Outer(outer)).n.t.y;
    sum += glint_at_na(int(1)).s.a + glint_at_na(int(0)).t.x + float(last);
    o = sum;
    gl_Position = p;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
