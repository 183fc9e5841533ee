struct Uniforms {
    float4 AmbientProduct;
    float4 DiffuseProduct;
    float4 SpecularProduct;
    row_major float4x4 ModelView;
    row_major float3x3 NormalMatrix;
    int _pad5_0;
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

float3 safe_normalize(float3 v, float3 fallback)
{
    float3 v_1 = (float3)0;
    float3 fallback_1 = (float3)0;
    float m = (float)0;

    v_1 = v;
    fallback_1 = fallback;
    float3 _e23 = v_1;
    float3 _e26 = v_1;
    float3 _e29 = v_1;
    m = max(abs(_e23.x), max(abs(_e26.y), abs(_e29.z)));
    float _e35 = m;
    if (!((_e35 > 0.0))) {
        float3 _e39 = fallback_1;
        return _e39;
    }
    float3 _e40 = v_1;
    float _e41 = m;
    v_1 = (_e40 / (_e41).xxx);
    float3 _e44 = v_1;
    float3 _e45 = v_1;
    float3 _e46 = v_1;
    return (_e44 * rsqrt(dot(_e45, _e46)));
}

void main_1()
{
    float3 pos = (float3)0;
    float3 L = (float3)0;
    float3 E = (float3)0;
    float3 N = (float3)0;
    float nl = (float)0;
    float nv = (float)0;
    float4 c = (float4)0;
    float3 h = (float3)0;
    float nh = (float)0;
    float local = (float)0;
    float local_1 = (float)0;
    float s = (float)0;

    float4x4 _e19 = uniforms.ModelView;
    float4 _e20 = vPosition_1;
    pos = mul(_e20, _e19).xyz;
    float4 _e24 = uniforms.LightPosition;
    float4 _e26 = uniforms.LightPosition;
    float3 _e28 = pos;
    const float3 _e33 = safe_normalize((_e24.xyz - (_e26.w * _e28)), (0.0).xxx);
    L = _e33;
    float3 _e35 = pos;
    const float3 _e41 = safe_normalize(-(_e35), float3(0.0, 0.0, 1.0));
    E = _e41;
    float3x3 _e43 = uniforms.NormalMatrix;
    float3 _e44 = vNormal_1;
    const float3 _e48 = safe_normalize(mul(_e44, _e43), (0.0).xxx);
    N = _e48;
    float3 _e50 = N;
    float3 _e51 = L;
    nl = dot(_e50, _e51);
    float3 _e54 = N;
    float3 _e55 = E;
    nv = dot(_e54, _e55);
    float4 _e58 = uniforms.AmbientProduct;
    c = _e58;
    float _e60 = nl;
    if ((_e60 > 0.0)) {
        {
            float4 _e63 = c;
            float _e64 = nl;
            float4 _e65 = uniforms.DiffuseProduct;
            c = (_e63 + (_e64 * _e65));
            float3 _e68 = L;
            float3 _e69 = E;
            h = (_e68 + _e69);
            float _e72 = nv;
            float3 _e75 = h;
            float3 _e76 = h;
            if (((_e72 > 0.0) && (dot(_e75, _e76) > 1e-12))) {
                {
                    float3 _e81 = N;
                    float3 _e82 = h;
                    nh = clamp(dot(_e81, normalize(_e82)), 0.0, 1.0);
                    float _e89 = uniforms.Shininess;
                    if ((_e89 == 0.0)) {
                        local_1 = 1.0;
                    } else {
                        float _e93 = nh;
                        if ((_e93 > 0.0)) {
                            float _e96 = nh;
                            float _e97 = uniforms.Shininess;
                            local = pow(_e96, _e97);
                        } else {
                            local = 0.0;
                        }
                        float _e101 = local;
                        local_1 = _e101;
                    }
                    float _e103 = local_1;
                    s = _e103;
                    float4 _e105 = c;
                    float _e106 = s;
                    float4 _e107 = uniforms.SpecularProduct;
                    c = (_e105 + (_e106 * _e107));
                }
            }
        }
    }
    float4x4 _e111 = uniforms.Projection;
    float4x4 _e112 = uniforms.ModelView;
    float4 _e114 = vPosition_1;
    gl_Position = mul(_e114, mul(_e112, _e111));
    float4 _e116 = c;
    float3 _e117 = _e116.xyz;
    color = float4(_e117.x, _e117.y, _e117.z, 1.0);
    float4 _e124 = gl_Position;
    float4 _e126 = gl_Position;
    gl_Position.z = ((_e124.z + _e126.w) * 0.5);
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
    float4 _e27 = color;
    float4 _e29 = gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e27, _e29);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.color, vertexoutput.gl_Position };
    return vertexoutput_1;
}
