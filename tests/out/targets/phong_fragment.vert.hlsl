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

struct VertexOutput {
    float3 fN : LOC0;
    float3 fE : LOC1;
    float3 fL : LOC2;
    float4 gl_Position : SV_Position;
};

static float4 vPosition_1 = (float4)0;
static float3 vNormal_1 = (float3)0;
static float3 fN = (float3)0;
static float3 fE = (float3)0;
static float3 fL = (float3)0;
cbuffer uniforms : register(b0) { Uniforms uniforms; }
static float4 gl_Position = (float4)0;

struct VertexOutput_main {
    float3 fN_1 : LOC0;
    float3 fE_1 : LOC1;
    float3 fL_1 : LOC2;
    float4 gl_Position_1 : SV_Position;
};

void main_1()
{
    float3 pos = (float3)0;

    float4x4 _e19 = uniforms.ModelView;
    float4 _e20 = vPosition_1;
    pos = mul(_e20, _e19).xyz;
    float4x4 _e24 = uniforms.ModelView;
    float3 _e25 = vNormal_1;
    fN = mul(float4(_e25.x, _e25.y, _e25.z, 0.0), _e24).xyz;
    float3 _e33 = pos;
    fE = -(_e33);
    float4 _e35 = uniforms.LightPosition;
    float3 _e37 = pos;
    fL = (_e35.xyz - _e37);
    float4x4 _e40 = uniforms.Projection;
    float4x4 _e41 = uniforms.ModelView;
    float4 _e43 = vPosition_1;
    gl_Position = mul(_e43, mul(_e41, _e40));
    float4 _e46 = gl_Position;
    float4 _e48 = gl_Position;
    gl_Position.z = ((_e46.z + _e48.w) * 0.5);
    return;
}

VertexOutput ConstructVertexOutput(float3 arg0, float3 arg1, float3 arg2, float4 arg3) {
    VertexOutput ret = (VertexOutput)0;
    ret.fN = arg0;
    ret.fE = arg1;
    ret.fL = arg2;
    ret.gl_Position = arg3;
    return ret;
}

VertexOutput_main main(float4 vPosition : LOC0, float3 vNormal : LOC1)
{
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    float3 _e29 = fN;
    float3 _e31 = fE;
    float3 _e33 = fL;
    float4 _e35 = gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e29, _e31, _e33, _e35);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.fN, vertexoutput.fE, vertexoutput.fL, vertexoutput.gl_Position };
    return vertexoutput_1;
}
