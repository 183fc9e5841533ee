struct Uniforms {
    row_major float4x4 ModelView;
    row_major float4x4 Projection;
    float4 LightPosition;
    float4 AmbientProduct;
    float4 DiffuseProduct;
    float4 SpecularProduct;
    float Shininess;
    int _end_pad_0;
    int _end_pad_1;
    int _end_pad_2;
};

struct FragmentOutput {
    float4 fragColor : SV_Target0;
};

static float4 fragColor = (float4)0;
static float3 fN_1 = (float3)0;
static float3 fE_1 = (float3)0;
static float3 fL_1 = (float3)0;
cbuffer uniforms : register(b0) { Uniforms uniforms; }

struct FragmentInput_main {
    float3 fN_2 : LOC0;
    float3 fE_2 : LOC1;
    float3 fL_2 : LOC2;
};

void main_1()
{
    float3 N = (float3)0;
    float3 E = (float3)0;
    float3 L = (float3)0;
    float3 R = (float3)0;
    float4 ambient = (float4)0;
    float Kd = (float)0;
    float4 diffuse = (float4)0;
    float Ks = (float)0;
    float4 specular = (float4)0;

    float3 _e18 = fN_1;
    N = normalize(_e18);
    float3 _e21 = fE_1;
    E = normalize(_e21);
    float3 _e24 = fL_1;
    L = normalize(_e24);
    float3 _e27 = L;
    float3 _e29 = N;
    R = reflect(-(_e27), _e29);
    float4 _e32 = uniforms.AmbientProduct;
    ambient = _e32;
    float3 _e34 = L;
    float3 _e35 = N;
    Kd = max(dot(_e34, _e35), 0.0);
    float _e40 = Kd;
    float4 _e41 = uniforms.DiffuseProduct;
    diffuse = (_e40 * _e41);
    float3 _e44 = R;
    float3 _e45 = E;
    float _e49 = uniforms.Shininess;
    Ks = pow(max(dot(_e44, _e45), 0.0), _e49);
    float _e52 = Ks;
    float4 _e53 = uniforms.SpecularProduct;
    specular = (_e52 * _e53);
    float3 _e56 = L;
    float3 _e57 = N;
    if ((dot(_e56, _e57) < 0.0)) {
        specular = float4(0.0, 0.0, 0.0, 1.0);
    }
    float4 _e66 = ambient;
    float4 _e67 = diffuse;
    float4 _e69 = specular;
    fragColor = ((_e66 + _e67) + _e69);
    fragColor.w = 1.0;
    return;
}

FragmentOutput ConstructFragmentOutput(float4 arg0) {
    FragmentOutput ret = (FragmentOutput)0;
    ret.fragColor = arg0;
    return ret;
}

FragmentOutput main(FragmentInput_main fragmentinput_main)
{
    float3 fN = fragmentinput_main.fN_2;
    float3 fE = fragmentinput_main.fE_2;
    float3 fL = fragmentinput_main.fL_2;
    fN_1 = fN;
    fE_1 = fE;
    fL_1 = fL;
    main_1();
    float4 _e29 = fragColor;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e29);
    return fragmentoutput;
}
