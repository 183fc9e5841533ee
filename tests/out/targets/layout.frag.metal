// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct FragmentOutput {
    metal::float4 fragColor;
};

void main_1(
    thread metal::float4& fragColor
) {
    fragColor = metal::float4(1.0);
    return;
}

struct main_Output {
    metal::float4 fragColor [[color(0)]];
};
fragment main_Output main_(
) {
    metal::float4 fragColor = {};
    main_1(fragColor);
    metal::float4 _e3 = fragColor;
    const auto _tmp = FragmentOutput {_e3};
    return main_Output { _tmp.fragColor };
}
