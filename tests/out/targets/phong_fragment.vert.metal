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
struct VertexOutput {
    metal::packed_float3 fN;
    metal::packed_float3 fE;
    metal::packed_float3 fL;
    metal::float4 gl_Position;
};

void main_1(
    thread metal::float4& vPosition_1,
    thread metal::float3& vNormal_1,
    thread metal::float3& fN,
    thread metal::float3& fE,
    thread metal::float3& fL,
    constant Uniforms& uniforms,
    thread metal::float4& gl_Position
) {
    metal::float3 pos = {};
    metal::float4x4 _e19 = uniforms.ModelView;
    metal::float4 _e20 = vPosition_1;
    pos = (_e19 * _e20).xyz;
    metal::float4x4 _e24 = uniforms.ModelView;
    metal::float3 _e25 = vNormal_1;
    fN = (_e24 * metal::float4(_e25.x, _e25.y, _e25.z, 0.0)).xyz;
    metal::float3 _e33 = pos;
    fE = -(_e33);
    metal::float4 _e35 = uniforms.LightPosition;
    metal::float3 _e37 = pos;
    fL = _e35.xyz - _e37;
    metal::float4x4 _e40 = uniforms.Projection;
    metal::float4x4 _e41 = uniforms.ModelView;
    metal::float4 _e43 = vPosition_1;
    gl_Position = (_e40 * _e41) * _e43;
    metal::float4 _e46 = gl_Position;
    metal::float4 _e48 = gl_Position;
    gl_Position.z = (_e46.z + _e48.w) * 0.5;
    return;
}

struct main_Input {
    metal::float4 vPosition [[attribute(0)]];
    metal::float3 vNormal [[attribute(1)]];
};
struct main_Output {
    metal::float3 fN [[user(loc0), center_perspective]];
    metal::float3 fE [[user(loc1), center_perspective]];
    metal::float3 fL [[user(loc2), center_perspective]];
    metal::float4 gl_Position [[position]];
};
vertex main_Output main_(
  main_Input varyings [[stage_in]]
, constant Uniforms& uniforms [[buffer(0)]]
) {
    metal::float4 vPosition_1 = {};
    metal::float3 vNormal_1 = {};
    metal::float3 fN = {};
    metal::float3 fE = {};
    metal::float3 fL = {};
    metal::float4 gl_Position = {};
    const auto vPosition = varyings.vPosition;
    const auto vNormal = varyings.vNormal;
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1(vPosition_1, vNormal_1, fN, fE, fL, uniforms, gl_Position);
    metal::float3 _e29 = fN;
    metal::float3 _e31 = fE;
    metal::float3 _e33 = fL;
    metal::float4 _e35 = gl_Position;
    const auto _tmp = VertexOutput {_e29, _e31, _e33, _e35};
    return main_Output { _tmp.fN, _tmp.fE, _tmp.fL, _tmp.gl_Position };
}
