// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct Uniforms {
    metal::float2 uScale;
    char _pad1[8];
    metal::float4 uTint;
};
struct FragmentOutput {
    metal::float4 fragColor;
};

void main_1(
    thread metal::float4& fragColor,
    thread metal::float2& vUV_1,
    metal::texture2d<float, metal::access::sample> uTex,
    metal::sampler uTex_sampler,
    constant Uniforms& uniforms
) {
    metal::float2 _e8 = vUV_1;
    metal::float4 _e9 = uTex.sample(uTex_sampler, _e8);
    metal::float4 _e10 = uniforms.uTint;
    fragColor = _e9 * _e10;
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
, constant Uniforms& uniforms [[buffer(0)]]
) {
    metal::float4 fragColor = {};
    metal::float2 vUV_1 = {};
    const auto vUV = varyings.vUV;
    vUV_1 = vUV;
    main_1(fragColor, vUV_1, uTex, uTex_sampler, uniforms);
    metal::float4 _e15 = fragColor;
    const auto _tmp = FragmentOutput {_e15};
    return main_Output { _tmp.fragColor };
}
