// language: metal1.2
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct Uniforms {
    float Shininess;
    char _pad1[12];
    metal::float3 LightDirection;
    metal::float4 Tint;
    int Count;
    uint Enabled;
    float NoDefault;
    char _pad6[4];
};
struct VertexOutput {
    metal::float4 gl_Position;
};

void main_1(
    thread metal::float4& vPosition_1,
    constant Uniforms& uniforms,
    thread metal::float4& gl_Position
) {
    float local = {};
    float on = {};
    uint _e13 = uniforms.Enabled;
    if (_e13 != 0u) {
        local = 1.0;
    } else {
        local = 0.0;
    }
    float _e19 = local;
    on = _e19;
    metal::float4 _e22 = vPosition_1;
    float _e23 = uniforms.Shininess;
    int _e25 = uniforms.Count;
    float _e28 = on;
    metal::float3 _e30 = uniforms.LightDirection;
    float _e31 = uniforms.NoDefault;
    metal::float4 _e36 = uniforms.Tint;
    gl_Position = (((_e22 * _e23) * static_cast<float>(_e25)) * _e28) + (metal::float4(_e30.x, _e30.y, _e30.z, _e31) * _e36);
    metal::float4 _e40 = gl_Position;
    metal::float4 _e42 = gl_Position;
    gl_Position.z = (_e40.z + _e42.w) * 0.5;
    return;
}

struct main_Input {
    metal::float4 vPosition [[attribute(0)]];
};
struct main_Output {
    metal::float4 gl_Position [[position]];
};
vertex main_Output main_(
  main_Input varyings [[stage_in]]
, constant Uniforms& uniforms [[buffer(0)]]
) {
    metal::float4 vPosition_1 = {};
    metal::float4 gl_Position = {};
    const auto vPosition = varyings.vPosition;
    vPosition_1 = vPosition;
    main_1(vPosition_1, uniforms, gl_Position);
    metal::float4 _e17 = gl_Position;
    const auto _tmp = VertexOutput {_e17};
    return main_Output { _tmp.gl_Position };
}
