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
    float4 Shading_color : LOC0;
    float4 gl_Position : SV_Position;
};

static float4 vPosition_1 = (float4)0;
static float3 vNormal_1 = (float3)0;
static float4 Shading_color = (float4)0;
cbuffer uniforms : register(b0) { Uniforms uniforms; }
static float4 gl_Position = (float4)0;

struct VertexOutput_main {
    float4 Shading_color_1 : LOC0;
    float4 gl_Position_1 : SV_Position;
};

void main_1()
{
    float3 pos = (float3)0;
    float3 L = (float3)0;
    float3 E = (float3)0;
    float3 H = (float3)0;
    float3 N = (float3)0;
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
    float3 _e32 = L;
    float3 _e33 = E;
    H = normalize((_e32 + _e33));
    float4x4 _e37 = uniforms.ModelView;
    float3 _e38 = vNormal_1;
    N = normalize(mul(float4(_e38.x, _e38.y, _e38.z, 0.0), _e37)).xyz;
    float4 _e48 = uniforms.AmbientProduct;
    ambient = _e48;
    float3 _e50 = L;
    float3 _e51 = N;
    cos_theta = max(dot(_e50, _e51), 0.0);
    float _e56 = cos_theta;
    float4 _e57 = uniforms.DiffuseProduct;
    diffuse = (_e56 * _e57);
    float3 _e60 = N;
    float3 _e61 = H;
    float _e65 = uniforms.Shininess;
    cos_phi = pow(max(dot(_e60, _e61), 0.0), _e65);
    float _e68 = cos_phi;
    float4 _e69 = uniforms.SpecularProduct;
    specular = (_e68 * _e69);
    float3 _e72 = L;
    float3 _e73 = N;
    if ((dot(_e72, _e73) < 0.0)) {
        specular = float4(0.0, 0.0, 0.0, 1.0);
    }
    float4x4 _e83 = uniforms.Projection;
    float4x4 _e84 = uniforms.ModelView;
    float4 _e86 = vPosition_1;
    gl_Position = mul(_e86, mul(_e84, _e83));
    float4 _e88 = ambient;
    float4 _e89 = diffuse;
    float4 _e91 = specular;
    Shading_color = ((_e88 + _e89) + _e91);
    Shading_color.w = 1.0;
    float4 _e96 = gl_Position;
    float4 _e98 = gl_Position;
    gl_Position.z = ((_e96.z + _e98.w) * 0.5);
    return;
}

VertexOutput ConstructVertexOutput(float4 arg0, float4 arg1) {
    VertexOutput ret = (VertexOutput)0;
    ret.Shading_color = arg0;
    ret.gl_Position = arg1;
    return ret;
}

VertexOutput_main main(float4 vPosition : LOC0, float3 vNormal : LOC1)
{
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    float4 _e25 = Shading_color;
    float4 _e27 = gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e25, _e27);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.Shading_color, vertexoutput.gl_Position };
    return vertexoutput_1;
}
