#version 450
struct F { mat2x3 m; vec2 t; };
struct glint_std140_F {
    vec4 m[2];
    vec2 t;
};
F glint_load_F(glint_std140_F v) {
    F r;
    r.m = mat2x3(mat2(v.m[0].xy, v.m[1].xy));
    r.t = v.t;
    return r;
}
layout(std140, set = 0, binding = 0) uniform B {
    glint_std140_F f;
    vec4 loose[2];
} inst;
layout(std140, set = 0, binding = 1) uniform C {
    glint_std140_F g;
};
layout(location = 0) in vec4 v;
void main() {
    vec2 p =mat2( (glint_load_F(inst.f)) .m) * v.xy +mat2( (glint_load_F(g)).m) * v.yx + (glint_load_F(inst.f)) .m[1].xy + (glint_load_F(g)).m[0].xy;
    gl_Position = vec4(p, 0.0, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
