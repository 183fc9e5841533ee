// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct Material {
    metal::float4 tint;
    float gain;
    char _pad2[12];
};
struct FragmentOutput {
    metal::float4 fragColor;
};

void main_1(
    thread metal::float2& vUV_1,
    thread metal::float4& fragColor,
    metal::texture2d<float, metal::access::sample> uTex,
    metal::sampler uTex_sampler,
    constant Material& material
) {
    metal::float2 _e9 = vUV_1;
    metal::float4 _e10 = uTex.sample(uTex_sampler, _e9);
    Material _e11 = material;
    Material _e14 = material;
    fragColor = (_e10 * _e11.tint) * _e14.gain;
    return;
}

struct main_Input {
    metal::float2 vUV [[user(loc0), center_perspective]];
};
struct main_Output {
    metal::float4 fragColor [[color(0)]];
};
fragment main_Output main_(
  main_Input varyings [[stage_in]]
, metal::texture2d<float, metal::access::sample> uTex [[texture(0)]]
, metal::sampler uTex_sampler [[sampler(0)]]
, constant Material& material [[buffer(2)]]
) {
    metal::float2 vUV_1 = {};
    metal::float4 fragColor = {};
    const auto vUV = varyings.vUV;
    vUV_1 = vUV;
    main_1(vUV_1, fragColor, uTex, uTex_sampler, material);
    metal::float4 _e16 = fragColor;
    const auto _tmp = FragmentOutput {_e16};
    return main_Output { _tmp.fragColor };
}
