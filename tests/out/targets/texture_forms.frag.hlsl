struct Uniforms {
    int uPick;
};

struct FragmentOutput {
    float4 fragColor : SV_Target0;
};

Texture2D<float4> uLayers_0_ : register(t0);
SamplerState uLayers_0_sampler : register(s0);
Texture2D<float4> uLayers_1_ : register(t1);
SamplerState uLayers_1_sampler : register(s1);
Texture2D<float4> uLayers_2_ : register(t2);
SamplerState uLayers_2_sampler : register(s2);
Texture2D<float4> uRect : register(t3);
SamplerState uRect_sampler : register(s3);
cbuffer uniforms : register(b0) { Uniforms uniforms; }
static float2 vUV_1 = (float2)0;
static float4 fragColor = (float4)0;

struct FragmentInput_main {
    float2 vUV_2 : LOC0;
};

float2 glint_rect_coord(float2 p, float2 size)
{
    float2 p_1 = (float2)0;
    float2 size_1 = (float2)0;

    p_1 = p;
    size_1 = size;
    float2 _e4 = p_1;
    float2 _e5 = size_1;
    return (_e4 / _e5);
}

float3 glint_rect_coord_1(float3 p_2, float2 size_2)
{
    float3 p_3 = (float3)0;
    float2 size_3 = (float2)0;

    p_3 = p_2;
    size_3 = size_2;
    float3 _e4 = p_3;
    float2 _e6 = size_3;
    float2 _e7 = (_e4.xy / _e6);
    float3 _e8 = p_3;
    return float3(_e7.x, _e7.y, _e8.z);
}

float4 glint_rect_coord_2(float4 p_4, float2 size_4)
{
    float4 p_5 = (float4)0;
    float2 size_5 = (float2)0;

    p_5 = p_4;
    size_5 = size_4;
    float4 _e4 = p_5;
    float2 _e6 = size_5;
    float2 _e7 = (_e4.xy / _e6);
    float4 _e8 = p_5;
    float2 _e9 = _e8.zw;
    return float4(_e7.x, _e7.y, _e9.x, _e9.y);
}

uint2 NagaMipDimensions2D(Texture2D<float4> tex, uint mip_level)
{
    uint4 ret;
    tex.GetDimensions(mip_level, ret.x, ret.y, ret.z);
    return ret.xy;
}

void main_1()
{
    float4 local = (float4)0;
    float4 local_1 = (float4)0;

    float2 _e12 = vUV_1;
    if ((_e12.y < 0.5)) {
        {
            int _e16 = uniforms.uPick;
            if ((int(_e16) == int(0))) {
                float4 _e22 = uLayers_0_.Sample(uLayers_0_sampler, (0.5).xx);
                local_1 = _e22;
            } else {
                int _e23 = uniforms.uPick;
                if ((int(_e23) == int(1))) {
                    float4 _e29 = uLayers_1_.Sample(uLayers_1_sampler, (0.5).xx);
                    local = _e29;
                } else {
                    float4 _e32 = uLayers_2_.Sample(uLayers_2_sampler, (0.5).xx);
                    local = _e32;
                }
                float4 _e34 = local;
                local_1 = _e34;
            }
            float4 _e36 = local_1;
            fragColor = _e36;
            return;
        }
    } else {
        {
            float2 _e37 = vUV_1;
            const float2 _e50 = glint_rect_coord(float2((floor((_e37.x * 4.0)) + 0.5), 0.5), float2(int2(NagaMipDimensions2D(uRect, int(0)))));
            float4 _e51 = uRect.Sample(uRect_sampler, _e50);
            fragColor = _e51;
            return;
        }
    }
}

FragmentOutput ConstructFragmentOutput(float4 arg0) {
    FragmentOutput ret = (FragmentOutput)0;
    ret.fragColor = arg0;
    return ret;
}

FragmentOutput main(FragmentInput_main fragmentinput_main)
{
    float2 vUV = fragmentinput_main.vUV_2;
    vUV_1 = vUV;
    main_1();
    float4 _e25 = fragColor;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e25);
    return fragmentoutput;
}
