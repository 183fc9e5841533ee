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
    metal::float3 H = {};
    metal::float3 N = {};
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
    metal::float3 _e32 = L;
    metal::float3 _e33 = E;
    H = metal::normalize(_e32 + _e33);
    metal::float4x4 _e37 = uniforms.ModelView;
    metal::float3 _e38 = vNormal_1;
    N = metal::normalize(_e37 * metal::float4(_e38.x, _e38.y, _e38.z, 0.0)).xyz;
    metal::float4 _e48 = uniforms.AmbientProduct;
    ambient = _e48;
    metal::float3 _e50 = L;
    metal::float3 _e51 = N;
    cos_theta = metal::max(metal::dot(_e50, _e51), 0.0);
    float _e56 = cos_theta;
    metal::float4 _e57 = uniforms.DiffuseProduct;
    diffuse = _e56 * _e57;
    metal::float3 _e60 = N;
    metal::float3 _e61 = H;
    float _e65 = uniforms.Shininess;
    cos_phi = metal::pow(metal::max(metal::dot(_e60, _e61), 0.0), _e65);
    float _e68 = cos_phi;
    metal::float4 _e69 = uniforms.SpecularProduct;
    specular = _e68 * _e69;
    metal::float3 _e72 = L;
    metal::float3 _e73 = N;
    if (metal::dot(_e72, _e73) < 0.0) {
        specular = metal::float4(0.0, 0.0, 0.0, 1.0);
    }
    metal::float4x4 _e83 = uniforms.Projection;
    metal::float4x4 _e84 = uniforms.ModelView;
    metal::float4 _e86 = vPosition_1;
    gl_Position = (_e83 * _e84) * _e86;
    metal::float4 _e88 = ambient;
    metal::float4 _e89 = diffuse;
    metal::float4 _e91 = specular;
    color = (_e88 + _e89) + _e91;
    color.w = 1.0;
    metal::float4 _e96 = gl_Position;
    metal::float4 _e98 = gl_Position;
    gl_Position.z = (_e96.z + _e98.w) * 0.5;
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
