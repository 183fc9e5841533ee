struct FragmentOutput {
    float4 fragColor : SV_Target0;
};

static float4 fragColor = (float4)0;

void main_1()
{
    fragColor = (1.0).xxxx;
    return;
}

FragmentOutput ConstructFragmentOutput(float4 arg0) {
    FragmentOutput ret = (FragmentOutput)0;
    ret.fragColor = arg0;
    return ret;
}

FragmentOutput main()
{
    main_1();
    float4 _e3 = fragColor;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e3);
    return fragmentoutput;
}
