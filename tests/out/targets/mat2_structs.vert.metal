// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct type_3 {
    metal::float2x3 inner[2];
};
struct Frame2_ {
    metal::float2x3 rot;
    metal::float2 t;
    char _pad2[8];
    metal::float3x3 skew;
    type_3 pair;
};
struct Pair2_ {
    metal::float2x3 a;
    float s;
    char _pad2[12];
    metal::float4x3 b;
};
struct type_7 {
    metal::float4 inner[2];
};
struct type_8 {
    metal::float4 inner[3];
};
struct type_9 {
    metal::float4 inner[4];
};
struct glint_std140_Frame2_ {
    type_7 rot;
    metal::float2 t;
    char _pad2[8];
    type_8 skew;
    type_9 pair;
};
struct glint_std140_Pair2_ {
    type_7 a;
    float s;
    char _pad2[12];
    type_9 b;
};
struct type_14 {
    glint_std140_Frame2_ inner[2];
};
struct Uniforms {
    type_14 frames;
    glint_std140_Pair2_ pair;
    type_7 loose;
};
struct VertexOutput {
    metal::float4 gl_Position;
};

Frame2_ glint_load_Frame2_(
    glint_std140_Frame2_ v
) {
    glint_std140_Frame2_ v_1 = {};
    Frame2_ r = {};
    v_1 = v;
    metal::float4 _e8 = v_1.rot.inner[0];
    metal::float2 _e9 = _e8.xy;
    metal::float4 _e13 = v_1.rot.inner[1];
    metal::float2 _e14 = _e13.xy;
    metal::float2x2 _e21 = metal::float2x2(metal::float2(_e9.x, _e9.y), metal::float2(_e14.x, _e14.y));
    r.rot = metal::float2x3(metal::float3(_e21[0].x, _e21[0].y, 0.0), metal::float3(_e21[1].x, _e21[1].y, 0.0));
    glint_std140_Frame2_ _e34 = v_1;
    r.t = _e34.t;
    metal::float4 _e40 = v_1.skew.inner[0];
    metal::float2 _e41 = _e40.xy;
    metal::float4 _e45 = v_1.skew.inner[1];
    metal::float2 _e46 = _e45.xy;
    metal::float4 _e50 = v_1.skew.inner[2];
    metal::float2 _e51 = _e50.xy;
    metal::float3x2 _e61 = metal::float3x2(metal::float2(_e41.x, _e41.y), metal::float2(_e46.x, _e46.y), metal::float2(_e51.x, _e51.y));
    r.skew = metal::float3x3(metal::float3(_e61[0].x, _e61[0].y, 0.0), metal::float3(_e61[1].x, _e61[1].y, 0.0), metal::float3(_e61[2].x, _e61[2].y, 1.0));
    metal::float4 _e87 = v_1.pair.inner[0];
    metal::float2 _e88 = _e87.xy;
    metal::float4 _e96 = v_1.pair.inner[1];
    metal::float2 _e97 = _e96.xy;
    metal::float2x2 _e104 = metal::float2x2(metal::float2(_e88.x, _e88.y), metal::float2(_e97.x, _e97.y));
    r.pair.inner[0] = metal::float2x3(metal::float3(_e104[0].x, _e104[0].y, 0.0), metal::float3(_e104[1].x, _e104[1].y, 0.0));
    metal::float4 _e126 = v_1.pair.inner[2];
    metal::float2 _e127 = _e126.xy;
    metal::float4 _e135 = v_1.pair.inner[3];
    metal::float2 _e136 = _e135.xy;
    metal::float2x2 _e143 = metal::float2x2(metal::float2(_e127.x, _e127.y), metal::float2(_e136.x, _e136.y));
    r.pair.inner[1] = metal::float2x3(metal::float3(_e143[0].x, _e143[0].y, 0.0), metal::float3(_e143[1].x, _e143[1].y, 0.0));
    Frame2_ _e155 = r;
    return _e155;
}

Pair2_ glint_load_Pair2_(
    glint_std140_Pair2_ v_2
) {
    glint_std140_Pair2_ v_3 = {};
    Pair2_ r_1 = {};
    v_3 = v_2;
    metal::float4 _e8 = v_3.a.inner[0];
    metal::float2 _e9 = _e8.xy;
    metal::float4 _e13 = v_3.a.inner[1];
    metal::float2 _e14 = _e13.xy;
    metal::float2x2 _e21 = metal::float2x2(metal::float2(_e9.x, _e9.y), metal::float2(_e14.x, _e14.y));
    r_1.a = metal::float2x3(metal::float3(_e21[0].x, _e21[0].y, 0.0), metal::float3(_e21[1].x, _e21[1].y, 0.0));
    glint_std140_Pair2_ _e34 = v_3;
    r_1.s = _e34.s;
    metal::float4 _e40 = v_3.b.inner[0];
    metal::float2 _e41 = _e40.xy;
    metal::float4 _e45 = v_3.b.inner[1];
    metal::float2 _e46 = _e45.xy;
    metal::float4 _e50 = v_3.b.inner[2];
    metal::float2 _e51 = _e50.xy;
    metal::float4 _e55 = v_3.b.inner[3];
    metal::float2 _e56 = _e55.xy;
    metal::float4x2 _e69 = metal::float4x2(metal::float2(_e41.x, _e41.y), metal::float2(_e46.x, _e46.y), metal::float2(_e51.x, _e51.y), metal::float2(_e56.x, _e56.y));
    r_1.b = metal::float4x3(metal::float3(_e69[0].x, _e69[0].y, 0.0), metal::float3(_e69[1].x, _e69[1].y, 0.0), metal::float3(_e69[2].x, _e69[2].y, 1.0), metal::float3(_e69[3].x, _e69[3].y, 0.0));
    Pair2_ _e89 = r_1;
    return _e89;
}

Frame2_ glint_at_frames(
    int i,
    constant Uniforms& uniforms
) {
    int i_1 = {};
    i_1 = i;
    int _e9 = i_1;
    glint_std140_Frame2_ _e11 = uniforms.frames.inner[_e9];
    Frame2_ _e12 = glint_load_Frame2_(_e11);
    return _e12;
}

Frame2_ moved(
    Frame2_ f,
    metal::float2 by
) {
    Frame2_ f_1 = {};
    metal::float2 by_1 = {};
    f_1 = f;
    by_1 = by;
    Frame2_ _e12 = f_1;
    metal::float2 _e14 = by_1;
    f_1.t = _e12.t + _e14;
    metal::float3 _e22 = f_1.rot[1];
    metal::float2 _e24 = by_1;
    metal::float2 _e26 = static_cast<metal::float2>(_e22.xy + _e24);
    f_1.rot[1] = metal::float3(_e26.x, _e26.y, 0.0);
    Frame2_ _e31 = f_1;
    return _e31;
}

void main_1(
    thread metal::float4& vPosition_1,
    constant Uniforms& uniforms,
    thread metal::float4& gl_Position
) {
    Frame2_ f_2 = {};
    Pair2_ p = {};
    metal::float2 q = {};
    Frame2_ _e9 = glint_at_frames(1, uniforms);
    Frame2_ _e12 = moved(_e9, metal::float2(0.5));
    f_2 = _e12;
    glint_std140_Pair2_ _e14 = uniforms.pair;
    Pair2_ _e15 = glint_load_Pair2_(_e14);
    metal::float4 _e26 = uniforms.loose.inner[0];
    metal::float2 _e27 = _e26.xy;
    metal::float4 _e30 = uniforms.loose.inner[1];
    metal::float2 _e31 = _e30.xy;
    metal::float2x2 _e39 = metal::float2x2(_e15.a[0].xy, _e15.a[1].xy) * metal::float2x2(metal::float2(_e27.x, _e27.y), metal::float2(_e31.x, _e31.y));
    glint_std140_Pair2_ _e51 = uniforms.pair;
    Pair2_ _e52 = glint_load_Pair2_(_e51);
    glint_std140_Pair2_ _e54 = uniforms.pair;
    Pair2_ _e55 = glint_load_Pair2_(_e54);
    metal::float4x2 _e67 = metal::float4x2(_e55.b[0].xy, _e55.b[1].xy, _e55.b[2].xy, _e55.b[3].xy);
    p = Pair2_ {metal::float2x3(metal::float3(_e39[0].x, _e39[0].y, 0.0), metal::float3(_e39[1].x, _e39[1].y, 0.0)), _e52.s, {}, metal::float4x3(metal::float3(_e67[0].x, _e67[0].y, 0.0), metal::float3(_e67[1].x, _e67[1].y, 0.0), metal::float3(_e67[2].x, _e67[2].y, 1.0), metal::float3(_e67[3].x, _e67[3].y, 0.0))};
    Frame2_ _e89 = f_2;
    metal::float4 _e98 = vPosition_1;
    Frame2_ _e101 = f_2;
    Frame2_ _e104 = f_2;
    metal::float4 _e115 = vPosition_1;
    metal::float3 _e124 = f_2.pair.inner[1][0];
    q = (((metal::float2x2(_e89.rot[0].xy, _e89.rot[1].xy) * _e98.xy) + _e101.t) + (metal::float3x2(_e104.skew[0].xy, _e104.skew[1].xy, _e104.skew[2].xy) * _e115.xyz)) + _e124.xy;
    metal::float2 _e128 = q;
    Pair2_ _e129 = p;
    metal::float2 _e138 = q;
    Pair2_ _e140 = p;
    metal::float4 _e153 = vPosition_1;
    Frame2_ _e159 = glint_at_frames(0, uniforms);
    q = _e128 + (((metal::float2x2(_e129.a[0].xy, _e129.a[1].xy) * _e138) + (metal::float4x2(_e140.b[0].xy, _e140.b[1].xy, _e140.b[2].xy, _e140.b[3].xy) * _e153)) + _e159.rot[1].xy);
    metal::float2 _e166 = q;
    gl_Position = metal::float4(_e166.x, _e166.y, 0.0, 1.0);
    metal::float4 _e173 = gl_Position;
    metal::float4 _e175 = gl_Position;
    gl_Position.z = (_e173.z + _e175.w) * 0.5;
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
    metal::float4 _e11 = gl_Position;
    const auto _tmp = VertexOutput {_e11};
    return main_Output { _tmp.gl_Position };
}
