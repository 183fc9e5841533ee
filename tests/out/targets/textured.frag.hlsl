struct Uniforms {
    float2 uScale;
    int _pad1_0;
    int _pad1_1;
    float4 uTint;
};

struct FragmentOutput {
    float4 fragColor : SV_Target0;
};

static float4 fragColor = (float4)0;
static float2 vUV_1 = (float2)0;
Texture2D<float4> uTex : register(t0);
SamplerState uTex_sampler : register(s0);
cbuffer uniforms : register(b0) { Uniforms uniforms; }

struct FragmentInput_main {
    float2 vUV_2 : LOC0;
};

void main_1()
{
    float2 _e8 = vUV_1;
    float4 _e9 = uTex.Sample(uTex_sampler, _e8);
    float4 _e10 = uniforms.uTint;
    fragColor = (_e9 * _e10);
    return;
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
    float4 _e15 = fragColor;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e15);
    return fragmentoutput;
}
