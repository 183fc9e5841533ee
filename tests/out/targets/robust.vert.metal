// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct Uniforms {
    metal::float4 AmbientProduct;
    metal::float4 DiffuseProduct;
    metal::float4 SpecularProduct;
    metal::float4x4 ModelView;
    metal::float3x3 NormalMatrix;
    metal::float4x4 Projection;
    metal::float4 LightPosition;
    float Shininess;
    char _pad8[12];
};
struct VertexOutput {
    metal::float4 color;
    metal::float4 gl_Position;
};

metal::float3 safe_normalize(
    metal::float3 v,
    metal::float3 fallback
) {
    metal::float3 v_1 = {};
    metal::float3 fallback_1 = {};
    float m = {};
    v_1 = v;
    fallback_1 = fallback;
    metal::float3 _e23 = v_1;
    metal::float3 _e26 = v_1;
    metal::float3 _e29 = v_1;
    m = metal::max(metal::abs(_e23.x), metal::max(metal::abs(_e26.y), metal::abs(_e29.z)));
    float _e35 = m;
    if (!((_e35 > 0.0))) {
        metal::float3 _e39 = fallback_1;
        return _e39;
    }
    metal::float3 _e40 = v_1;
    float _e41 = m;
    v_1 = _e40 / metal::float3(_e41);
    metal::float3 _e44 = v_1;
    metal::float3 _e45 = v_1;
    metal::float3 _e46 = v_1;
    return _e44 * metal::rsqrt(metal::dot(_e45, _e46));
}

void main_1(
    thread metal::float4& vPosition_1,
    thread metal::float3& vNormal_1,
    thread metal::float4& color,
    constant Uniforms& uniforms,
    thread metal::float4& gl_Position
) {
    metal::float3 pos = {};
    metal::float3 L = {};
    metal::float3 E = {};
    metal::float3 N = {};
    float nl = {};
    float nv = {};
    metal::float4 c = {};
    metal::float3 h = {};
    float nh = {};
    float local = {};
    float local_1 = {};
    float s = {};
    metal::float4x4 _e19 = uniforms.ModelView;
    metal::float4 _e20 = vPosition_1;
    pos = (_e19 * _e20).xyz;
    metal::float4 _e24 = uniforms.LightPosition;
    metal::float4 _e26 = uniforms.LightPosition;
    metal::float3 _e28 = pos;
    metal::float3 _e33 = safe_normalize(_e24.xyz - (_e26.w * _e28), metal::float3(0.0));
    L = _e33;
    metal::float3 _e35 = pos;
    metal::float3 _e41 = safe_normalize(-(_e35), metal::float3(0.0, 0.0, 1.0));
    E = _e41;
    metal::float3x3 _e43 = uniforms.NormalMatrix;
    metal::float3 _e44 = vNormal_1;
    metal::float3 _e48 = safe_normalize(_e43 * _e44, metal::float3(0.0));
    N = _e48;
    metal::float3 _e50 = N;
    metal::float3 _e51 = L;
    nl = metal::dot(_e50, _e51);
    metal::float3 _e54 = N;
    metal::float3 _e55 = E;
    nv = metal::dot(_e54, _e55);
    metal::float4 _e58 = uniforms.AmbientProduct;
    c = _e58;
    float _e60 = nl;
    if (_e60 > 0.0) {
        {
            metal::float4 _e63 = c;
            float _e64 = nl;
            metal::float4 _e65 = uniforms.DiffuseProduct;
            c = _e63 + (_e64 * _e65);
            metal::float3 _e68 = L;
            metal::float3 _e69 = E;
            h = _e68 + _e69;
            float _e72 = nv;
            metal::float3 _e75 = h;
            metal::float3 _e76 = h;
            if ((_e72 > 0.0) && (metal::dot(_e75, _e76) > 0.000000000001)) {
                {
                    metal::float3 _e81 = N;
                    metal::float3 _e82 = h;
                    nh = metal::clamp(metal::dot(_e81, metal::normalize(_e82)), 0.0, 1.0);
                    float _e89 = uniforms.Shininess;
                    if (_e89 == 0.0) {
                        local_1 = 1.0;
                    } else {
                        float _e93 = nh;
                        if (_e93 > 0.0) {
                            float _e96 = nh;
                            float _e97 = uniforms.Shininess;
                            local = metal::pow(_e96, _e97);
                        } else {
                            local = 0.0;
                        }
                        float _e101 = local;
                        local_1 = _e101;
                    }
                    float _e103 = local_1;
                    s = _e103;
                    metal::float4 _e105 = c;
                    float _e106 = s;
                    metal::float4 _e107 = uniforms.SpecularProduct;
                    c = _e105 + (_e106 * _e107);
                }
            }
        }
    }
    metal::float4x4 _e111 = uniforms.Projection;
    metal::float4x4 _e112 = uniforms.ModelView;
    metal::float4 _e114 = vPosition_1;
    gl_Position = (_e111 * _e112) * _e114;
    metal::float4 _e116 = c;
    metal::float3 _e117 = _e116.xyz;
    color = metal::float4(_e117.x, _e117.y, _e117.z, 1.0);
    metal::float4 _e124 = gl_Position;
    metal::float4 _e126 = gl_Position;
    gl_Position.z = (_e124.z + _e126.w) * 0.5;
    return;
}

struct main_Input {
    metal::float4 vPosition [[attribute(0)]];
    metal::float3 vNormal [[attribute(1)]];
};
struct main_Output {
    metal::float4 color [[user(loc0), center_perspective]];
    metal::float4 gl_Position [[position]];
};
vertex main_Output main_(
  main_Input varyings [[stage_in]]
, constant Uniforms& uniforms [[buffer(0)]]
) {
    metal::float4 vPosition_1 = {};
    metal::float3 vNormal_1 = {};
    metal::float4 color = {};
    metal::float4 gl_Position = {};
    const auto vPosition = varyings.vPosition;
    const auto vNormal = varyings.vNormal;
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1(vPosition_1, vNormal_1, color, uniforms, gl_Position);
    metal::float4 _e27 = color;
    metal::float4 _e29 = gl_Position;
    const auto _tmp = VertexOutput {_e27, _e29};
    return main_Output { _tmp.color, _tmp.gl_Position };
}
