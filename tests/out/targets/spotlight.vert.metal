// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct Uniforms {
    metal::float4 AmbientProduct;
    metal::float4 DiffuseProduct;
    metal::float4 SpecularProduct;
    metal::float4x4 ModelView;
    metal::float4x4 Projection;
    metal::float4 LightPosition;
    metal::packed_float3 SpotDirection;
    float SpotCutoff;
    float SpotExponent;
    float Shininess;
    char _pad10[8];
};
struct VertexOutput {
    metal::float4 color;
    metal::float4 gl_Position;
};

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
    metal::float3 H = {};
    metal::float3 N = {};
    float cos_phi_spot = {};
    float spot = 0.0;
    metal::float4 ambient = {};
    metal::float4 diffuse = {};
    metal::float4 specular = {};
    metal::float4x4 _e23 = uniforms.ModelView;
    metal::float4 _e24 = vPosition_1;
    pos = (_e23 * _e24).xyz;
    metal::float4 _e28 = uniforms.LightPosition;
    metal::float3 _e30 = pos;
    L = metal::normalize(_e28.xyz - _e30);
    metal::float3 _e34 = pos;
    E = metal::normalize(-(_e34));
    metal::float3 _e38 = L;
    metal::float3 _e39 = E;
    H = metal::normalize(_e38 + _e39);
    metal::float4x4 _e43 = uniforms.ModelView;
    metal::float3 _e44 = vNormal_1;
    N = metal::normalize(_e43 * metal::float4(_e44.x, _e44.y, _e44.z, 0.0)).xyz;
    metal::float3 _e54 = L;
    metal::float3 _e56 = uniforms.SpotDirection;
    cos_phi_spot = metal::dot(-(_e54), metal::normalize(_e56));
    float _e62 = cos_phi_spot;
    float _e63 = uniforms.SpotCutoff;
    if (_e62 >= metal::cos(_e63)) {
        float _e66 = cos_phi_spot;
        float _e69 = uniforms.SpotExponent;
        spot = metal::pow(metal::max(_e66, 0.0), _e69);
    }
    metal::float4 _e71 = uniforms.AmbientProduct;
    ambient = _e71;
    metal::float3 _e73 = L;
    metal::float3 _e74 = N;
    metal::float4 _e78 = uniforms.DiffuseProduct;
    diffuse = metal::max(metal::dot(_e73, _e74), 0.0) * _e78;
    metal::float3 _e81 = N;
    metal::float3 _e82 = H;
    float _e86 = uniforms.Shininess;
    metal::float4 _e88 = uniforms.SpecularProduct;
    specular = metal::pow(metal::max(metal::dot(_e81, _e82), 0.0), _e86) * _e88;
    metal::float3 _e91 = L;
    metal::float3 _e92 = N;
    if (metal::dot(_e91, _e92) < 0.0) {
        specular = metal::float4(0.0, 0.0, 0.0, 1.0);
    }
    metal::float4x4 _e102 = uniforms.Projection;
    metal::float4x4 _e103 = uniforms.ModelView;
    metal::float4 _e105 = vPosition_1;
    gl_Position = (_e102 * _e103) * _e105;
    metal::float4 _e107 = ambient;
    float _e108 = spot;
    metal::float4 _e109 = diffuse;
    metal::float4 _e110 = specular;
    color = _e107 + (_e108 * (_e109 + _e110));
    color.w = 1.0;
    metal::float4 _e117 = gl_Position;
    metal::float4 _e119 = gl_Position;
    gl_Position.z = (_e117.z + _e119.w) * 0.5;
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
    metal::float4 _e31 = color;
    metal::float4 _e33 = gl_Position;
    const auto _tmp = VertexOutput {_e31, _e33};
    return main_Output { _tmp.color, _tmp.gl_Position };
}
