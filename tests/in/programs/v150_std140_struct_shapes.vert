#version 150
// Every shape of std140 rule 9 (structs align and pad to 16) that naga's GLSL front end and
// WGSL's own layout get wrong: structs of scalars, of 2-vectors, nested, in arrays, in a block.
struct S { float a; };
struct V2 { vec2 a; float b; };
struct Quad { float a, b, c, d; };
struct Nested { float f; S s; vec2 t; };
struct Outer { vec4 w; float g; Nested n; };
uniform vec3 v;
uniform S s;
uniform float x;
uniform V2 v2;
uniform float y;
uniform Quad q;
uniform S sa[3];
uniform float z;
uniform Nested nested;
uniform Outer outer;
uniform Nested na[2];
uniform int last;
in vec4 p;
out float o;
void main() {
    float sum = v.x + s.a + x + v2.a.y + v2.b + y + q.a + q.d + z;
    for (int i = 0; i < 3; i++)
        sum += sa[i].a;
    S copy = nested.s;
    sum += nested.f + copy.a + nested.t.x + outer.w.z + outer.g + outer.n.s.a + outer.n.t.y;
    sum += na[1].s.a + na[0].t.x + float(last);
    o = sum;
    gl_Position = p;
}
