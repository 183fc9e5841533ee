struct Uniforms {
    float4 AmbientProduct;
    float4 DiffuseProduct;
    float4 SpecularProduct;
    row_major float4x4 ModelView;
    row_major float4x4 Projection;
    float4 LightPosition;
    float3 SpotDirection;
    float SpotCutoff;
    float SpotExponent;
    float Shininess;
    int _end_pad_0;
    int _end_pad_1;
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
    float3 H = (float3)0;
    float3 N = (float3)0;
    float cos_phi_spot = (float)0;
    float spot = 0.0;
    float4 ambient = (float4)0;
    float4 diffuse = (float4)0;
    float4 specular = (float4)0;

    float4x4 _e23 = uniforms.ModelView;
    float4 _e24 = vPosition_1;
    pos = mul(_e24, _e23).xyz;
    float4 _e28 = uniforms.LightPosition;
    float3 _e30 = pos;
    L = normalize((_e28.xyz - _e30));
    float3 _e34 = pos;
    E = normalize(-(_e34));
    float3 _e38 = L;
    float3 _e39 = E;
    H = normalize((_e38 + _e39));
    float4x4 _e43 = uniforms.ModelView;
    float3 _e44 = vNormal_1;
    N = normalize(mul(float4(_e44.x, _e44.y, _e44.z, 0.0), _e43)).xyz;
    float3 _e54 = L;
    float3 _e56 = uniforms.SpotDirection;
    cos_phi_spot = dot(-(_e54), normalize(_e56));
    float _e62 = cos_phi_spot;
    float _e63 = uniforms.SpotCutoff;
    if ((_e62 >= cos(_e63))) {
        float _e66 = cos_phi_spot;
        float _e69 = uniforms.SpotExponent;
        spot = pow(max(_e66, 0.0), _e69);
    }
    float4 _e71 = uniforms.AmbientProduct;
    ambient = _e71;
    float3 _e73 = L;
    float3 _e74 = N;
    float4 _e78 = uniforms.DiffuseProduct;
    diffuse = (max(dot(_e73, _e74), 0.0) * _e78);
    float3 _e81 = N;
    float3 _e82 = H;
    float _e86 = uniforms.Shininess;
    float4 _e88 = uniforms.SpecularProduct;
    specular = (pow(max(dot(_e81, _e82), 0.0), _e86) * _e88);
    float3 _e91 = L;
    float3 _e92 = N;
    if ((dot(_e91, _e92) < 0.0)) {
        specular = float4(0.0, 0.0, 0.0, 1.0);
    }
    float4x4 _e102 = uniforms.Projection;
    float4x4 _e103 = uniforms.ModelView;
    float4 _e105 = vPosition_1;
    gl_Position = mul(_e105, mul(_e103, _e102));
    float4 _e107 = ambient;
    float _e108 = spot;
    float4 _e109 = diffuse;
    float4 _e110 = specular;
    color = (_e107 + (_e108 * (_e109 + _e110)));
    color.w = 1.0;
    float4 _e117 = gl_Position;
    float4 _e119 = gl_Position;
    gl_Position.z = ((_e117.z + _e119.w) * 0.5);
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
    float4 _e31 = color;
    float4 _e33 = gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e31, _e33);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.color, vertexoutput.gl_Position };
    return vertexoutput_1;
}
