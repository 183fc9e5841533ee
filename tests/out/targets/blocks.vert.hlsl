struct Uniforms {
    float2 uScale;
};

struct Transform {
    float2 offset;
};

struct VertexOutput {
    float2 vUV : LOC0;
    float4 gl_Position : SV_Position;
};

static float2 aPosition_1 = (float2)0;
static float2 aUV_1 = (float2)0;
static float2 vUV = (float2)0;
cbuffer uniforms : register(b0) { Uniforms uniforms; }
cbuffer global : register(b1) { Transform global; }
static float4 gl_Position = (float4)0;

struct VertexOutput_main {
    float2 vUV_1 : LOC0;
    float4 gl_Position_1 : SV_Position;
};

void main_1()
{
    float2 _e7 = aUV_1;
    vUV = _e7;
    float2 _e9 = aPosition_1;
    float2 _e10 = uniforms.uScale;
    float2 _e12 = global.offset;
    float2 _e13 = ((_e9 * _e10) + _e12);
    gl_Position = float4(_e13.x, _e13.y, 0.0, 1.0);
    float4 _e20 = gl_Position;
    float4 _e22 = gl_Position;
    gl_Position.z = ((_e20.z + _e22.w) * 0.5);
    return;
}

VertexOutput ConstructVertexOutput(float2 arg0, float4 arg1) {
    VertexOutput ret = (VertexOutput)0;
    ret.vUV = arg0;
    ret.gl_Position = arg1;
    return ret;
}

VertexOutput_main main(float2 aPosition : LOC0, float2 aUV : LOC1)
{
    aPosition_1 = aPosition;
    aUV_1 = aUV;
    main_1();
    float2 _e15 = vUV;
    float4 _e17 = gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e15, _e17);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.vUV, vertexoutput.gl_Position };
    return vertexoutput_1;
}
