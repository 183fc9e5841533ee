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
    float Shininess;
    char _pad7[12];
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
    metal::float3 N = {};
    metal::float3 R = {};
    metal::float4 ambient = {};
    float cos_theta = {};
    metal::float4 diffuse = {};
    float cos_phi = {};
    metal::float4 specular = {};
    metal::float4x4 _e17 = uniforms.ModelView;
    metal::float4 _e18 = vPosition_1;
    pos = (_e17 * _e18).xyz;
    metal::float4 _e22 = uniforms.LightPosition;
    metal::float3 _e24 = pos;
    L = metal::normalize(_e22.xyz - _e24);
    metal::float3 _e28 = pos;
    E = metal::normalize(-(_e28));
    metal::float4x4 _e32 = uniforms.ModelView;
    metal::float3 _e33 = vNormal_1;
    N = metal::normalize(_e32 * metal::float4(_e33.x, _e33.y, _e33.z, 0.0)).xyz;
    metal::float3 _e44 = L;
    metal::float3 _e45 = N;
    metal::float3 _e48 = N;
    metal::float3 _e50 = L;
    R = ((2.0 * metal::dot(_e44, _e45)) * _e48) - _e50;
    metal::float4 _e53 = uniforms.AmbientProduct;
    ambient = _e53;
    metal::float3 _e55 = L;
    metal::float3 _e56 = N;
    cos_theta = metal::max(metal::dot(_e55, _e56), 0.0);
    float _e61 = cos_theta;
    metal::float4 _e62 = uniforms.DiffuseProduct;
    diffuse = _e61 * _e62;
    metal::float3 _e65 = R;
    metal::float3 _e66 = E;
    float _e70 = uniforms.Shininess;
    cos_phi = metal::pow(metal::max(metal::dot(_e65, _e66), 0.0), _e70);
    float _e73 = cos_phi;
    metal::float4 _e74 = uniforms.SpecularProduct;
    specular = _e73 * _e74;
    metal::float3 _e77 = L;
    metal::float3 _e78 = N;
    if (metal::dot(_e77, _e78) < 0.0) {
        specular = metal::float4(0.0, 0.0, 0.0, 1.0);
    }
    metal::float4x4 _e88 = uniforms.Projection;
    metal::float4x4 _e89 = uniforms.ModelView;
    metal::float4 _e91 = vPosition_1;
    gl_Position = (_e88 * _e89) * _e91;
    metal::float4 _e93 = ambient;
    metal::float4 _e94 = diffuse;
    metal::float4 _e96 = specular;
    color = (_e93 + _e94) + _e96;
    color.w = 1.0;
    metal::float4 _e101 = gl_Position;
    metal::float4 _e103 = gl_Position;
    gl_Position.z = (_e101.z + _e103.w) * 0.5;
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
    metal::float4 _e25 = color;
    metal::float4 _e27 = gl_Position;
    const auto _tmp = VertexOutput {_e25, _e27};
    return main_Output { _tmp.color, _tmp.gl_Position };
}
