#version 330 core
struct Inner {
    vec2 uv;
    float w;
};
struct Outer {
    vec3 p;
    Inner inner;
    float tail;
};
struct Lone {
    float s;
};
struct glint_std140_Inner {
    vec2 uv;
    float w;
};
struct glint_std140_Outer {
    vec3 p;
    glint_std140_Inner inner;
    float tail;
};
struct glint_std140_Lone {
    float s;
    float glint_pad0_;
    float glint_pad1_;
    float glint_pad2_;
};
struct Uniforms {
    vec3 a3_;
    float afterA3_;
    vec3 b3_;
    vec3 c3_;
    vec4 w4_[4];
    vec4 uv3_[3];
    vec4 m2_[2];
    mat3x3 m3_;
    vec4 m32_[3];
    glint_std140_Inner one;
    glint_std140_Inner two[2];
    uint flag;
    ivec2 iv2_;
    uint u1_;
    glint_std140_Outer nested;
    float beforeLone;
    float glint_pad0_;
    float glint_pad1_;
    float glint_pad2_;
    glint_std140_Lone lone;
    float afterLone;
    float glint_pad3_;
    float glint_pad4_;
    float glint_pad5_;
    glint_std140_Lone lones[2];
};
struct VertexOutput {
    vec4 gen_gl_Position;
};
vec4 vPosition_1 = vec4(0.0);

layout(std140) uniform Uniforms_block { Uniforms uniforms; };

vec4 gen_gl_Position = vec4(0.0);

layout(location = 0) in vec4 _p2vs_location0;

Inner glint_load_Inner(glint_std140_Inner v) {
    glint_std140_Inner v_1 = glint_std140_Inner(vec2(0.0), 0.0);
    Inner r = Inner(vec2(0.0), 0.0);
    v_1 = v;
    glint_std140_Inner _e5 = v_1;
    r.uv = _e5.uv;
    glint_std140_Inner _e8 = v_1;
    r.w = _e8.w;
    Inner _e10 = r;
    return _e10;
}

Outer glint_load_Outer(glint_std140_Outer v_2) {
    glint_std140_Outer v_3 = glint_std140_Outer(vec3(0.0), glint_std140_Inner(vec2(0.0), 0.0), 0.0);
    Outer r_1 = Outer(vec3(0.0), Inner(vec2(0.0), 0.0), 0.0);
    v_3 = v_2;
    glint_std140_Outer _e5 = v_3;
    r_1.p = _e5.p;
    glint_std140_Outer _e8 = v_3;
    Inner _e10 = glint_load_Inner(_e8.inner);
    r_1.inner = _e10;
    glint_std140_Outer _e12 = v_3;
    r_1.tail = _e12.tail;
    Outer _e14 = r_1;
    return _e14;
}

Lone glint_load_Lone(glint_std140_Lone v_4) {
    glint_std140_Lone v_5 = glint_std140_Lone(0.0, 0.0, 0.0, 0.0);
    Lone r_2 = Lone(0.0);
    v_5 = v_4;
    glint_std140_Lone _e5 = v_5;
    r_2.s = _e5.s;
    Lone _e7 = r_2;
    return _e7;
}

float glint_at_w4_(int i) {
    int i_1 = 0;
    i_1 = i;
    int _e53 = i_1;
    vec4 _e55 = uniforms.w4_[_e53];
    return _e55.x;
}

vec2 glint_at_uv3_(int i_2) {
    int i_3 = 0;
    i_3 = i_2;
    int _e53 = i_3;
    vec4 _e55 = uniforms.uv3_[_e53];
    return _e55.xy;
}

Inner glint_at_two(int i_4) {
    int i_5 = 0;
    i_5 = i_4;
    int _e53 = i_5;
    glint_std140_Inner _e55 = uniforms.two[_e53];
    Inner _e56 = glint_load_Inner(_e55);
    return _e56;
}

Lone glint_at_lones(int i_6) {
    int i_7 = 0;
    i_7 = i_6;
    int _e53 = i_7;
    glint_std140_Lone _e55 = uniforms.lones[_e53];
    Lone _e56 = glint_load_Lone(_e55);
    return _e56;
}

void main_1() {
    float s = 0.0;
    float local = 0.0;
    float _e51 = uniforms.afterA3_;
    vec3 _e52 = uniforms.a3_;
    vec3 _e55 = uniforms.b3_;
    vec3 _e58 = uniforms.c3_;
    float _e63 = glint_at_w4_(1);
    vec2 _e67 = glint_at_uv3_(2);
    vec4 _e73 = uniforms.m2_[0];
    vec2 _e74 = _e73.xy;
    vec4 _e77 = uniforms.m2_[1];
    vec2 _e78 = _e77.xy;
    vec3 _e91 = uniforms.m3_[2];
    vec4 _e97 = uniforms.m32_[0];
    vec2 _e98 = _e97.xy;
    vec4 _e101 = uniforms.m32_[1];
    vec2 _e102 = _e101.xy;
    vec4 _e105 = uniforms.m32_[2];
    vec2 _e106 = _e105.xy;
    s = ((((((((_e51 + _e52.x) + _e55.y) + _e58.z) + _e63) + _e67.y) + mat2x2(vec2(_e74.x, _e74.y), vec2(_e78.x, _e78.y))[1].x) + _e91.z) + mat3x2(vec2(_e98.x, _e98.y), vec2(_e102.x, _e102.y), vec2(_e106.x, _e106.y))[2].y);
    float _e121 = s;
    glint_std140_Inner _e122 = uniforms.one;
    Inner _e123 = glint_load_Inner(_e122);
    Inner _e127 = glint_at_two(1);
    uint _e131 = uniforms.flag;
    if ((_e131 != 0u)) {
        local = 1.0;
    } else {
        local = 0.0;
    }
    float _e137 = local;
    ivec2 _e139 = uniforms.iv2_;
    uint _e143 = uniforms.u1_;
    s = (_e121 + ((((_e123.w + _e127.uv.x) + _e137) + float(_e139.y)) + float(_e143)));
    float _e147 = s;
    glint_std140_Outer _e148 = uniforms.nested;
    Outer _e149 = glint_load_Outer(_e148);
    glint_std140_Outer _e152 = uniforms.nested;
    Outer _e153 = glint_load_Outer(_e152);
    glint_std140_Outer _e157 = uniforms.nested;
    Outer _e158 = glint_load_Outer(_e157);
    s = (_e147 + ((_e149.p.x + _e153.inner.w) + _e158.tail));
    float _e162 = s;
    float _e163 = uniforms.beforeLone;
    glint_std140_Lone _e164 = uniforms.lone;
    Lone _e165 = glint_load_Lone(_e164);
    float _e168 = uniforms.afterLone;
    Lone _e172 = glint_at_lones(1);
    s = (_e162 + (((_e163 + _e165.s) + _e168) + _e172.s));
    vec4 _e177 = vPosition_1;
    float _e178 = s;
    gen_gl_Position = (_e177 * _e178);
    return;
}

void main() {
    vec4 vPosition = _p2vs_location0;
    vPosition_1 = vPosition;
    main_1();
    vec4 _e55 = gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e55);
    gl_Position = _tmp_return.gen_gl_Position;
    return;
}

