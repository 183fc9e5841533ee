struct Material {
    float4 tint;
    float gain;
    int _end_pad_0;
    int _end_pad_1;
    int _end_pad_2;
};

struct FragmentOutput {
    float4 fragColor : SV_Target0;
};

static float2 vUV_1 = (float2)0;
static float4 fragColor = (float4)0;
Texture2D<float4> uTex : register(t0);
SamplerState uTex_sampler : register(s0);
cbuffer material : register(b2) { Material material; }

struct FragmentInput_main {
    float2 vUV_2 : LOC0;
};

void main_1()
{
    float2 _e9 = vUV_1;
    float4 _e10 = uTex.Sample(uTex_sampler, _e9);
    Material _e11 = material;
    Material _e14 = material;
    fragColor = ((_e10 * _e11.tint) * _e14.gain);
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
    float4 _e16 = fragColor;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e16);
    return fragmentoutput;
}
