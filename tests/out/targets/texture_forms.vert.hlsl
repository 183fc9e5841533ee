struct VertexOutput {
    float2 vUV : LOC0;
    float4 gl_Position : SV_Position;
};

static float2 aPosition_1 = (float2)0;
static float2 aUV_1 = (float2)0;
static float2 vUV = (float2)0;
static float4 gl_Position = (float4)0;

struct VertexOutput_main {
    float2 vUV_1 : LOC0;
    float4 gl_Position_1 : SV_Position;
};

void main_1()
{
    float2 _e3 = aUV_1;
    vUV = _e3;
    float2 _e5 = aPosition_1;
    gl_Position = float4(_e5.x, _e5.y, 0.0, 1.0);
    float4 _e12 = gl_Position;
    float4 _e14 = gl_Position;
    gl_Position.z = ((_e12.z + _e14.w) * 0.5);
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
    float2 _e11 = vUV;
    float4 _e13 = gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e11, _e13);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.vUV, vertexoutput.gl_Position };
    return vertexoutput_1;
}
