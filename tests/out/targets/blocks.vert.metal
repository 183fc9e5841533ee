// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct Uniforms {
    metal::float2 uScale;
};
struct Transform {
    metal::float2 offset;
};
struct VertexOutput {
    metal::float2 vUV;
    metal::float4 gl_Position;
};

void main_1(
    thread metal::float2& aPosition_1,
    thread metal::float2& aUV_1,
    thread metal::float2& vUV,
    constant Uniforms& uniforms,
    constant Transform& global,
    thread metal::float4& gl_Position
) {
    metal::float2 _e7 = aUV_1;
    vUV = _e7;
    metal::float2 _e9 = aPosition_1;
    metal::float2 _e10 = uniforms.uScale;
    metal::float2 _e12 = global.offset;
    metal::float2 _e13 = (_e9 * _e10) + _e12;
    gl_Position = metal::float4(_e13.x, _e13.y, 0.0, 1.0);
    metal::float4 _e20 = gl_Position;
    metal::float4 _e22 = gl_Position;
    gl_Position.z = (_e20.z + _e22.w) * 0.5;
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
, constant Uniforms& uniforms [[buffer(0)]]
, constant Transform& global [[buffer(1)]]
) {
    metal::float2 aPosition_1 = {};
    metal::float2 aUV_1 = {};
    metal::float2 vUV = {};
    metal::float4 gl_Position = {};
    const auto aPosition = varyings.aPosition;
    const auto aUV = varyings.aUV;
    aPosition_1 = aPosition;
    aUV_1 = aUV;
    main_1(aPosition_1, aUV_1, vUV, uniforms, global, gl_Position);
    metal::float2 _e15 = vUV;
    metal::float4 _e17 = gl_Position;
    const auto _tmp = VertexOutput {_e15, _e17};
    return main_Output { _tmp.vUV, _tmp.gl_Position };
}
