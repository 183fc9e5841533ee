// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct Inner {
    metal::float2 uv;
    float w;
    char _pad2[4];
};
struct Outer {
    metal::float3 p;
    Inner inner;
    float tail;
    char _pad3[12];
};
struct Lone {
    float s;
};
struct glint_std140_Inner {
    metal::float2 uv;
    float w;
    char _pad2[4];
};
struct glint_std140_Outer {
    metal::float3 p;
    glint_std140_Inner inner;
    float tail;
    char _pad3[12];
};
struct glint_std140_Lone {
    float s;
    float glint_pad0_;
    float glint_pad1_;
    float glint_pad2_;
};
struct type_4 {
    metal::float4 inner[4];
};
struct type_5 {
    metal::float4 inner[3];
};
struct type_6 {
    metal::float4 inner[2];
};
struct type_8 {
    glint_std140_Inner inner[2];
};
struct type_11 {
    glint_std140_Lone inner[2];
};
struct Uniforms {
    metal::packed_float3 a3_;
    float afterA3_;
    metal::float3 b3_;
    metal::float3 c3_;
    type_4 w4_;
    type_5 uv3_;
    type_6 m2_;
    metal::float3x3 m3_;
    type_5 m32_;
    glint_std140_Inner one;
    type_8 two;
    uint flag;
    char _pad12[4];
    metal::int2 iv2_;
    uint u1_;
    char _pad14[12];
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
    type_11 lones;
};
struct VertexOutput {
    metal::float4 gl_Position;
};

Inner glint_load_Inner(
    glint_std140_Inner v
) {
    glint_std140_Inner v_1 = {};
    Inner r = {};
    v_1 = v;
    glint_std140_Inner _e5 = v_1;
    r.uv = _e5.uv;
    glint_std140_Inner _e8 = v_1;
    r.w = _e8.w;
    Inner _e10 = r;
    return _e10;
}

Outer glint_load_Outer(
    glint_std140_Outer v_2
) {
    glint_std140_Outer v_3 = {};
    Outer r_1 = {};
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

Lone glint_load_Lone(
    glint_std140_Lone v_4
) {
    glint_std140_Lone v_5 = {};
    Lone r_2 = {};
    v_5 = v_4;
    glint_std140_Lone _e5 = v_5;
    r_2.s = _e5.s;
    Lone _e7 = r_2;
    return _e7;
}

float glint_at_w4_(
    int i,
    constant Uniforms& uniforms
) {
    int i_1 = {};
    i_1 = i;
    int _e53 = i_1;
    metal::float4 _e55 = uniforms.w4_.inner[_e53];
    return _e55.x;
}

metal::float2 glint_at_uv3_(
    int i_2,
    constant Uniforms& uniforms
) {
    int i_3 = {};
    i_3 = i_2;
    int _e53 = i_3;
    metal::float4 _e55 = uniforms.uv3_.inner[_e53];
    return _e55.xy;
}

Inner glint_at_two(
    int i_4,
    constant Uniforms& uniforms
) {
    int i_5 = {};
    i_5 = i_4;
    int _e53 = i_5;
    glint_std140_Inner _e55 = uniforms.two.inner[_e53];
    Inner _e56 = glint_load_Inner(_e55);
    return _e56;
}

Lone glint_at_lones(
    int i_6,
    constant Uniforms& uniforms
) {
    int i_7 = {};
    i_7 = i_6;
    int _e53 = i_7;
    glint_std140_Lone _e55 = uniforms.lones.inner[_e53];
    Lone _e56 = glint_load_Lone(_e55);
    return _e56;
}

void main_1(
    thread metal::float4& vPosition_1,
    constant Uniforms& uniforms,
    thread metal::float4& gl_Position
) {
    float s = {};
    float local = {};
    float _e51 = uniforms.afterA3_;
    metal::float3 _e52 = uniforms.a3_;
    metal::float3 _e55 = uniforms.b3_;
    metal::float3 _e58 = uniforms.c3_;
    float _e63 = glint_at_w4_(1, uniforms);
    metal::float2 _e67 = glint_at_uv3_(2, uniforms);
    metal::float4 _e73 = uniforms.m2_.inner[0];
    metal::float2 _e74 = _e73.xy;
    metal::float4 _e77 = uniforms.m2_.inner[1];
    metal::float2 _e78 = _e77.xy;
    metal::float3 _e91 = uniforms.m3_[2];
    metal::float4 _e97 = uniforms.m32_.inner[0];
    metal::float2 _e98 = _e97.xy;
    metal::float4 _e101 = uniforms.m32_.inner[1];
    metal::float2 _e102 = _e101.xy;
    metal::float4 _e105 = uniforms.m32_.inner[2];
    metal::float2 _e106 = _e105.xy;
    s = (((((((_e51 + _e52.x) + _e55.y) + _e58.z) + _e63) + _e67.y) + metal::float2x2(metal::float2(_e74.x, _e74.y), metal::float2(_e78.x, _e78.y))[1].x) + _e91.z) + metal::float3x2(metal::float2(_e98.x, _e98.y), metal::float2(_e102.x, _e102.y), metal::float2(_e106.x, _e106.y))[2].y;
    float _e121 = s;
    glint_std140_Inner _e122 = uniforms.one;
    Inner _e123 = glint_load_Inner(_e122);
    Inner _e127 = glint_at_two(1, uniforms);
    uint _e131 = uniforms.flag;
    if (_e131 != 0u) {
        local = 1.0;
    } else {
        local = 0.0;
    }
    float _e137 = local;
    metal::int2 _e139 = uniforms.iv2_;
    uint _e143 = uniforms.u1_;
    s = _e121 + ((((_e123.w + _e127.uv.x) + _e137) + static_cast<float>(_e139.y)) + static_cast<float>(_e143));
    float _e147 = s;
    glint_std140_Outer _e148 = uniforms.nested;
    Outer _e149 = glint_load_Outer(_e148);
    glint_std140_Outer _e152 = uniforms.nested;
    Outer _e153 = glint_load_Outer(_e152);
    glint_std140_Outer _e157 = uniforms.nested;
    Outer _e158 = glint_load_Outer(_e157);
    s = _e147 + ((_e149.p.x + _e153.inner.w) + _e158.tail);
    float _e162 = s;
    float _e163 = uniforms.beforeLone;
    glint_std140_Lone _e164 = uniforms.lone;
    Lone _e165 = glint_load_Lone(_e164);
    float _e168 = uniforms.afterLone;
    Lone _e172 = glint_at_lones(1, uniforms);
    s = _e162 + (((_e163 + _e165.s) + _e168) + _e172.s);
    metal::float4 _e177 = vPosition_1;
    float _e178 = s;
    gl_Position = _e177 * _e178;
    metal::float4 _e181 = gl_Position;
    metal::float4 _e183 = gl_Position;
    gl_Position.z = (_e181.z + _e183.w) * 0.5;
    return;
}

struct main_Input {
    metal::float4 vPosition [[attribute(0)]];
};
struct main_Output {
    metal::float4 gl_Position [[position]];
};
vertex main_Output main_(
  main_Input varyings [[stage_in]]
, constant Uniforms& uniforms [[buffer(0)]]
) {
    metal::float4 vPosition_1 = {};
    metal::float4 gl_Position = {};
    const auto vPosition = varyings.vPosition;
    vPosition_1 = vPosition;
    main_1(vPosition_1, uniforms, gl_Position);
    metal::float4 _e55 = gl_Position;
    const auto _tmp = VertexOutput {_e55};
    return main_Output { _tmp.gl_Position };
}
