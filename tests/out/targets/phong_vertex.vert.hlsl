struct Uniforms {
    float4 AmbientProduct;
    float4 DiffuseProduct;
    float4 SpecularProduct;
    row_major float4x4 ModelView;
    row_major float4x4 Projection;
    float4 LightPosition;
    float Shininess;
    int _end_pad_0;
    int _end_pad_1;
    int _end_pad_2;
};

struct VertexOutput {
    float4 color : LOC0;
    float4 gl_Position : SV_Position;
};

static float4 vPosition_1 = (float4)0;
static float3 vNormal_1 = (float3)0;
static float4 color = (float4)0;
cbuffer uniforms : register(b0) { Uniforms uniforms; }
static float4 gl_Position = (float4)0;

struct VertexOutput_main {
    float4 color_1 : LOC0;
    float4 gl_Position_1 : SV_Position;
};

void main_1()
{
    float3 pos = (float3)0;
    float3 L = (float3)0;
    float3 E = (float3)0;
    float3 N = (float3)0;
    float3 R = (float3)0;
    float4 ambient = (float4)0;
    float cos_theta = (float)0;
    float4 diffuse = (float4)0;
    float cos_phi = (float)0;
    float4 specular = (float4)0;

    float4x4 _e17 = uniforms.ModelView;
    float4 _e18 = vPosition_1;
    pos = mul(_e18, _e17).xyz;
    float4 _e22 = uniforms.LightPosition;
    float3 _e24 = pos;
    L = normalize((_e22.xyz - _e24));
    float3 _e28 = pos;
    E = normalize(-(_e28));
    float4x4 _e32 = uniforms.ModelView;
    float3 _e33 = vNormal_1;
    N = normalize(mul(float4(_e33.x, _e33.y, _e33.z, 0.0), _e32)).xyz;
    float3 _e44 = L;
    float3 _e45 = N;
    float3 _e48 = N;
    float3 _e50 = L;
    R = (((2.0 * dot(_e44, _e45)) * _e48) - _e50);
    float4 _e53 = uniforms.AmbientProduct;
    ambient = _e53;
    float3 _e55 = L;
    float3 _e56 = N;
    cos_theta = max(dot(_e55, _e56), 0.0);
    float _e61 = cos_theta;
    float4 _e62 = uniforms.DiffuseProduct;
    diffuse = (_e61 * _e62);
    float3 _e65 = R;
    float3 _e66 = E;
    float _e70 = uniforms.Shininess;
    cos_phi = pow(max(dot(_e65, _e66), 0.0), _e70);
    float _e73 = cos_phi;
    float4 _e74 = uniforms.SpecularProduct;
    specular = (_e73 * _e74);
    float3 _e77 = L;
    float3 _e78 = N;
    if ((dot(_e77, _e78) < 0.0)) {
        specular = float4(0.0, 0.0, 0.0, 1.0);
    }
    float4x4 _e88 = uniforms.Projection;
    float4x4 _e89 = uniforms.ModelView;
    float4 _e91 = vPosition_1;
    gl_Position = mul(_e91, mul(_e89, _e88));
    float4 _e93 = ambient;
    float4 _e94 = diffuse;
    float4 _e96 = specular;
    color = ((_e93 + _e94) + _e96);
    color.w = 1.0;
    float4 _e101 = gl_Position;
    float4 _e103 = gl_Position;
    gl_Position.z = ((_e101.z + _e103.w) * 0.5);
    return;
}

VertexOutput ConstructVertexOutput(float4 arg0, float4 arg1) {
    VertexOutput ret = (VertexOutput)0;
    ret.color = arg0;
    ret.gl_Position = arg1;
    return ret;
}

VertexOutput_main main(float4 vPosition : LOC0, float3 vNormal : LOC1)
{
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    float4 _e25 = color;
    float4 _e27 = gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e25, _e27);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.color, vertexoutput.gl_Position };
    return vertexoutput_1;
}
