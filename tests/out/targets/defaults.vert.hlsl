struct Uniforms {
    float Shininess;
    int _pad1_0;
    int _pad1_1;
    int _pad1_2;
    float3 LightDirection;
    int _pad2_0;
    float4 Tint;
    int Count;
    uint Enabled;
    float NoDefault;
    int _end_pad_0;
};

struct VertexOutput {
    float4 gl_Position : SV_Position;
};

static float4 vPosition_1 = (float4)0;
cbuffer uniforms : register(b0) { Uniforms uniforms; }
static float4 gl_Position = (float4)0;

struct VertexOutput_main {
    float4 gl_Position_1 : SV_Position;
};

void main_1()
{
    float local = (float)0;
    float on = (float)0;

    uint _e13 = uniforms.Enabled;
    if ((_e13 != 0u)) {
        local = 1.0;
    } else {
        local = 0.0;
    }
    float _e19 = local;
    on = _e19;
    float4 _e22 = vPosition_1;
    float _e23 = uniforms.Shininess;
    int _e25 = uniforms.Count;
    float _e28 = on;
    float3 _e30 = uniforms.LightDirection;
    float _e31 = uniforms.NoDefault;
    float4 _e36 = uniforms.Tint;
    gl_Position = ((((_e22 * _e23) * float(_e25)) * _e28) + (float4(_e30.x, _e30.y, _e30.z, _e31) * _e36));
    float4 _e40 = gl_Position;
    float4 _e42 = gl_Position;
    gl_Position.z = ((_e40.z + _e42.w) * 0.5);
    return;
}

VertexOutput ConstructVertexOutput(float4 arg0) {
    VertexOutput ret = (VertexOutput)0;
    ret.gl_Position = arg0;
    return ret;
}

VertexOutput_main main(float4 vPosition : LOC0)
{
    vPosition_1 = vPosition;
    main_1();
    float4 _e17 = gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e17);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.gl_Position };
    return vertexoutput_1;
}
