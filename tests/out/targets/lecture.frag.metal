// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct FragmentOutput {
    metal::float4 fragColor;
};

void main_1(
    thread metal::float4& fragColor,
    thread metal::float4& color_1
) {
    metal::float4 _e2 = color_1;
    fragColor = _e2;
    return;
}

struct main_Input {
    metal::float4 color [[user(loc0), center_perspective]];
};
struct main_Output {
    metal::float4 fragColor [[color(0)]];
};
fragment main_Output main_(
  main_Input varyings [[stage_in]]
) {
    metal::float4 fragColor = {};
    metal::float4 color_1 = {};
    const auto color = varyings.color;
    color_1 = color;
    main_1(fragColor, color_1);
    metal::float4 _e7 = fragColor;
    const auto _tmp = FragmentOutput {_e7};
    return main_Output { _tmp.fragColor };
}
