#version 330
// A struct with a matCx2 member inside uniform blocks, with and without an instance name.
struct F { mat2 m; vec2 t; };
layout(std140) uniform B { F f; mat2 loose; } inst;
layout(std140) uniform C { F g; };
in vec4 v;
void main() {
    vec2 p = inst.f.m * v.xy + g.m * v.yx + inst.f.m[1] + g.m[0];
    gl_Position = vec4(p, 0.0, 1.0);
}
