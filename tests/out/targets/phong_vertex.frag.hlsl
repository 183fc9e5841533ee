struct FragmentOutput {
    float4 fragColor : SV_Target0;
};

static float4 fragColor = (float4)0;
static float4 color_1 = (float4)0;

struct FragmentInput_main {
    float4 color_2 : LOC0;
};

void main_1()
{
    float4 _e2 = color_1;
    fragColor = _e2;
    return;
}

FragmentOutput ConstructFragmentOutput(float4 arg0) {
    FragmentOutput ret = (FragmentOutput)0;
    ret.fragColor = arg0;
    return ret;
}

FragmentOutput main(FragmentInput_main fragmentinput_main)
{
    float4 color = fragmentinput_main.color_2;
    color_1 = color;
    main_1();
    float4 _e7 = fragColor;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e7);
    return fragmentoutput;
}
