// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct Uniforms {
    int uPick;
};
struct FragmentOutput {
    metal::float4 fragColor;
};

metal::float2 glint_rect_coord(
    metal::float2 p,
    metal::float2 size
) {
    metal::float2 p_1 = {};
    metal::float2 size_1 = {};
    p_1 = p;
    size_1 = size;
    metal::float2 _e4 = p_1;
    metal::float2 _e5 = size_1;
    return _e4 / _e5;
}

metal::float3 glint_rect_coord_1(
    metal::float3 p_2,
    metal::float2 size_2
) {
    metal::float3 p_3 = {};
    metal::float2 size_3 = {};
    p_3 = p_2;
    size_3 = size_2;
    metal::float3 _e4 = p_3;
    metal::float2 _e6 = size_3;
    metal::float2 _e7 = _e4.xy / _e6;
    metal::float3 _e8 = p_3;
    return metal::float3(_e7.x, _e7.y, _e8.z);
}

metal::float4 glint_rect_coord_2(
    metal::float4 p_4,
    metal::float2 size_4
) {
    metal::float4 p_5 = {};
    metal::float2 size_5 = {};
    p_5 = p_4;
    size_5 = size_4;
    metal::float4 _e4 = p_5;
    metal::float2 _e6 = size_5;
    metal::float2 _e7 = _e4.xy / _e6;
    metal::float4 _e8 = p_5;
    metal::float2 _e9 = _e8.zw;
    return metal::float4(_e7.x, _e7.y, _e9.x, _e9.y);
}

void main_1(
    metal::texture2d<float, metal::access::sample> uLayers_0_,
    metal::sampler uLayers_0_sampler,
    metal::texture2d<float, metal::access::sample> uLayers_1_,
    metal::sampler uLayers_1_sampler,
    metal::texture2d<float, metal::access::sample> uLayers_2_,
    metal::sampler uLayers_2_sampler,
    metal::texture2d<float, metal::access::sample> uRect,
    metal::sampler uRect_sampler,
    constant Uniforms& uniforms,
    thread metal::float2& vUV_1,
    thread metal::float4& fragColor
) {
    metal::float4 local = {};
    metal::float4 local_1 = {};
    metal::float2 _e12 = vUV_1;
    if (_e12.y < 0.5) {
        {
            int _e16 = uniforms.uPick;
            if (static_cast<int>(_e16) == 0) {
                metal::float4 _e22 = uLayers_0_.sample(uLayers_0_sampler, metal::float2(0.5));
                local_1 = _e22;
            } else {
                int _e23 = uniforms.uPick;
                if (static_cast<int>(_e23) == 1) {
                    metal::float4 _e29 = uLayers_1_.sample(uLayers_1_sampler, metal::float2(0.5));
                    local = _e29;
                } else {
                    metal::float4 _e32 = uLayers_2_.sample(uLayers_2_sampler, metal::float2(0.5));
                    local = _e32;
                }
                metal::float4 _e34 = local;
                local_1 = _e34;
            }
            metal::float4 _e36 = local_1;
            fragColor = _e36;
            return;
        }
    } else {
        {
            metal::float2 _e37 = vUV_1;
            metal::float2 _e50 = glint_rect_coord(metal::float2(metal::floor(_e37.x * 4.0) + 0.5, 0.5), static_cast<metal::float2>(static_cast<metal::int2>(metal::uint2(uRect.get_width(0), uRect.get_height(0)))));
            metal::float4 _e51 = uRect.sample(uRect_sampler, _e50);
            fragColor = _e51;
            return;
        }
    }
}

struct main_Input {
    metal::float2 vUV [[user(loc0), center_perspective]];
};
struct main_Output {
    metal::float4 fragColor [[color(0)]];
};
fragment main_Output main_(
  main_Input varyings [[stage_in]]
, metal::texture2d<float, metal::access::sample> uLayers_0_ [[texture(0)]]
, metal::sampler uLayers_0_sampler [[sampler(0)]]
, metal::texture2d<float, metal::access::sample> uLayers_1_ [[texture(1)]]
, metal::sampler uLayers_1_sampler [[sampler(1)]]
, metal::texture2d<float, metal::access::sample> uLayers_2_ [[texture(2)]]
, metal::sampler uLayers_2_sampler [[sampler(2)]]
, metal::texture2d<float, metal::access::sample> uRect [[texture(3)]]
, metal::sampler uRect_sampler [[sampler(3)]]
, constant Uniforms& uniforms [[buffer(0)]]
) {
    metal::float2 vUV_1 = {};
    metal::float4 fragColor = {};
    const auto vUV = varyings.vUV;
    vUV_1 = vUV;
    main_1(uLayers_0_, uLayers_0_sampler, uLayers_1_, uLayers_1_sampler, uLayers_2_, uLayers_2_sampler, uRect, uRect_sampler, uniforms, vUV_1, fragColor);
    metal::float4 _e25 = fragColor;
    const auto _tmp = FragmentOutput {_e25};
    return main_Output { _tmp.fragColor };
}
