// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct VertexOutput {
    metal::float2 vUV;
    metal::float4 gl_Position;
};

void main_1(
    thread metal::float2& aPosition_1,
    thread metal::float2& aUV_1,
    thread metal::float2& vUV,
    thread metal::float4& gl_Position
) {
    metal::float2 _e3 = aUV_1;
    vUV = _e3;
    metal::float2 _e5 = aPosition_1;
    gl_Position = metal::float4(_e5.x, _e5.y, 0.0, 1.0);
    metal::float4 _e12 = gl_Position;
    metal::float4 _e14 = gl_Position;
    gl_Position.z = (_e12.z + _e14.w) * 0.5;
    return;
}

struct main_Input {
    metal::float2 aPosition [[attribute(0)]];
    metal::float2 aUV [[attribute(1)]];
};
struct main_Output {
    metal::float2 vUV [[user(loc0), center_perspective]];
    metal::float4 gl_Position [[position]];
};
vertex main_Output main_(
  main_Input varyings [[stage_in]]
) {
    metal::float2 aPosition_1 = {};
    metal::float2 aUV_1 = {};
    metal::float2 vUV = {};
    metal::float4 gl_Position = {};
    const auto aPosition = varyings.aPosition;
    const auto aUV = varyings.aUV;
    aPosition_1 = aPosition;
    aUV_1 = aUV;
    main_1(aPosition_1, aUV_1, vUV, gl_Position);
    metal::float2 _e11 = vUV;
    metal::float4 _e13 = gl_Position;
    const auto _tmp = VertexOutput {_e11, _e13};
    return main_Output { _tmp.vUV, _tmp.gl_Position };
}
