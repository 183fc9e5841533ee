// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct Uniforms {
    metal::float4x4 ModelView;
    metal::float4x4 Projection;
    metal::float4 LightPosition;
    metal::float4 AmbientProduct;
    metal::float4 DiffuseProduct;
    metal::float4 SpecularProduct;
    float Shininess;
    char _pad7[12];
};
struct FragmentOutput {
    metal::float4 fragColor;
};

void main_1(
    thread metal::float4& fragColor,
    thread metal::float3& fN_1,
    thread metal::float3& fE_1,
    thread metal::float3& fL_1,
    constant Uniforms& uniforms
) {
    metal::float3 N = {};
    metal::float3 E = {};
    metal::float3 L = {};
    metal::float3 R = {};
    metal::float4 ambient = {};
    float Kd = {};
    metal::float4 diffuse = {};
    float Ks = {};
    metal::float4 specular = {};
    metal::float3 _e18 = fN_1;
    N = metal::normalize(_e18);
    metal::float3 _e21 = fE_1;
    E = metal::normalize(_e21);
    metal::float3 _e24 = fL_1;
    L = metal::normalize(_e24);
    metal::float3 _e27 = L;
    metal::float3 _e29 = N;
    R = metal::reflect(-(_e27), _e29);
    metal::float4 _e32 = uniforms.AmbientProduct;
    ambient = _e32;
    metal::float3 _e34 = L;
    metal::float3 _e35 = N;
    Kd = metal::max(metal::dot(_e34, _e35), 0.0);
    float _e40 = Kd;
    metal::float4 _e41 = uniforms.DiffuseProduct;
    diffuse = _e40 * _e41;
    metal::float3 _e44 = R;
    metal::float3 _e45 = E;
    float _e49 = uniforms.Shininess;
    Ks = metal::pow(metal::max(metal::dot(_e44, _e45), 0.0), _e49);
    float _e52 = Ks;
    metal::float4 _e53 = uniforms.SpecularProduct;
    specular = _e52 * _e53;
    metal::float3 _e56 = L;
    metal::float3 _e57 = N;
    if (metal::dot(_e56, _e57) < 0.0) {
        specular = metal::float4(0.0, 0.0, 0.0, 1.0);
    }
    metal::float4 _e66 = ambient;
    metal::float4 _e67 = diffuse;
    metal::float4 _e69 = specular;
    fragColor = (_e66 + _e67) + _e69;
    fragColor.w = 1.0;
    return;
}

struct main_Input {
    metal::float3 fN [[user(loc0), center_perspective]];
    metal::float3 fE [[user(loc1), center_perspective]];
    metal::float3 fL [[user(loc2), center_perspective]];
};
struct main_Output {
    metal::float4 fragColor [[color(0)]];
};
fragment main_Output main_(
  main_Input varyings [[stage_in]]
, constant Uniforms& uniforms [[buffer(0)]]
) {
    metal::float4 fragColor = {};
    metal::float3 fN_1 = {};
    metal::float3 fE_1 = {};
    metal::float3 fL_1 = {};
    const auto fN = varyings.fN;
    const auto fE = varyings.fE;
    const auto fL = varyings.fL;
    fN_1 = fN;
    fE_1 = fE;
    fL_1 = fL;
    main_1(fragColor, fN_1, fE_1, fL_1, uniforms);
    metal::float4 _e29 = fragColor;
    const auto _tmp = FragmentOutput {_e29};
    return main_Output { _tmp.fragColor };
}
