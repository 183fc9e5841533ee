struct Frame2_ {
    row_major float2x3 rot;
    int _pad1_0;
    float2 t;
    int _pad2_0;
    int _pad2_1;
    row_major float3x3 skew;
    int _pad3_0;
    row_major float2x3 pair[2];
    int _end_pad_0;
};

struct Pair2_ {
    row_major float2x3 a;
    int _pad1_0;
    float s;
    int _pad2_0;
    int _pad2_1;
    int _pad2_2;
    row_major float4x3 b;
    int _end_pad_0;
};

struct glint_std140_Frame2_ {
    float4 rot[2];
    float2 t;
    int _pad2_0;
    int _pad2_1;
    float4 skew[3];
    float4 pair[4];
};

struct glint_std140_Pair2_ {
    float4 a[2];
    float s;
    int _pad2_0;
    int _pad2_1;
    int _pad2_2;
    float4 b[4];
};

struct Uniforms {
    glint_std140_Frame2_ frames[2];
    glint_std140_Pair2_ pair;
    float4 loose[2];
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

Frame2_ glint_load_Frame2_(glint_std140_Frame2_ v)
{
    glint_std140_Frame2_ v_1 = (glint_std140_Frame2_)0;
    Frame2_ r = (Frame2_)0;

    v_1 = v;
    float4 _e8 = v_1.rot[0];
    float2 _e9 = _e8.xy;
    float4 _e13 = v_1.rot[1];
    float2 _e14 = _e13.xy;
    float2x2 _e21 = float2x2(float2(_e9.x, _e9.y), float2(_e14.x, _e14.y));
    r.rot = float2x3(float3(_e21[0].x, _e21[0].y, 0.0), float3(_e21[1].x, _e21[1].y, 0.0));
    glint_std140_Frame2_ _e34 = v_1;
    r.t = _e34.t;
    float4 _e40 = v_1.skew[0];
    float2 _e41 = _e40.xy;
    float4 _e45 = v_1.skew[1];
    float2 _e46 = _e45.xy;
    float4 _e50 = v_1.skew[2];
    float2 _e51 = _e50.xy;
    float3x2 _e61 = float3x2(float2(_e41.x, _e41.y), float2(_e46.x, _e46.y), float2(_e51.x, _e51.y));
    r.skew = float3x3(float3(_e61[0].x, _e61[0].y, 0.0), float3(_e61[1].x, _e61[1].y, 0.0), float3(_e61[2].x, _e61[2].y, 1.0));
    float4 _e87 = v_1.pair[0];
    float2 _e88 = _e87.xy;
    float4 _e96 = v_1.pair[1];
    float2 _e97 = _e96.xy;
    float2x2 _e104 = float2x2(float2(_e88.x, _e88.y), float2(_e97.x, _e97.y));
    r.pair[int(0)] = float2x3(float3(_e104[0].x, _e104[0].y, 0.0), float3(_e104[1].x, _e104[1].y, 0.0));
    float4 _e126 = v_1.pair[2];
    float2 _e127 = _e126.xy;
    float4 _e135 = v_1.pair[3];
    float2 _e136 = _e135.xy;
    float2x2 _e143 = float2x2(float2(_e127.x, _e127.y), float2(_e136.x, _e136.y));
    r.pair[int(1)] = float2x3(float3(_e143[0].x, _e143[0].y, 0.0), float3(_e143[1].x, _e143[1].y, 0.0));
    Frame2_ _e155 = r;
    const Frame2_ frame2_ = _e155;
    return frame2_;
}

Pair2_ glint_load_Pair2_(glint_std140_Pair2_ v_2)
{
    glint_std140_Pair2_ v_3 = (glint_std140_Pair2_)0;
    Pair2_ r_1 = (Pair2_)0;

    v_3 = v_2;
    float4 _e8 = v_3.a[0];
    float2 _e9 = _e8.xy;
    float4 _e13 = v_3.a[1];
    float2 _e14 = _e13.xy;
    float2x2 _e21 = float2x2(float2(_e9.x, _e9.y), float2(_e14.x, _e14.y));
    r_1.a = float2x3(float3(_e21[0].x, _e21[0].y, 0.0), float3(_e21[1].x, _e21[1].y, 0.0));
    glint_std140_Pair2_ _e34 = v_3;
    r_1.s = _e34.s;
    float4 _e40 = v_3.b[0];
    float2 _e41 = _e40.xy;
    float4 _e45 = v_3.b[1];
    float2 _e46 = _e45.xy;
    float4 _e50 = v_3.b[2];
    float2 _e51 = _e50.xy;
    float4 _e55 = v_3.b[3];
    float2 _e56 = _e55.xy;
    float4x2 _e69 = float4x2(float2(_e41.x, _e41.y), float2(_e46.x, _e46.y), float2(_e51.x, _e51.y), float2(_e56.x, _e56.y));
    r_1.b = float4x3(float3(_e69[0].x, _e69[0].y, 0.0), float3(_e69[1].x, _e69[1].y, 0.0), float3(_e69[2].x, _e69[2].y, 1.0), float3(_e69[3].x, _e69[3].y, 0.0));
    Pair2_ _e89 = r_1;
    const Pair2_ pair2_ = _e89;
    return pair2_;
}

Frame2_ glint_at_frames(int i)
{
    int i_1 = (int)0;

    i_1 = i;
    int _e9 = i_1;
    glint_std140_Frame2_ _e11 = uniforms.frames[_e9];
    const Frame2_ _e12 = glint_load_Frame2_(_e11);
    const Frame2_ frame2_1 = _e12;
    return frame2_1;
}

Frame2_ moved(Frame2_ f, float2 by)
{
    Frame2_ f_1 = (Frame2_)0;
    float2 by_1 = (float2)0;

    f_1 = f;
    by_1 = by;
    Frame2_ _e12 = f_1;
    float2 _e14 = by_1;
    f_1.t = (_e12.t + _e14);
    float3 _e22 = f_1.rot[1];
    float2 _e24 = by_1;
    float2 _e26 = float2((_e22.xy + _e24));
    f_1.rot[int(1)] = float3(_e26.x, _e26.y, 0.0);
    Frame2_ _e31 = f_1;
    const Frame2_ frame2_2 = _e31;
    return frame2_2;
}

Pair2_ ConstructPair2_(float2x3 arg0, float arg1, float4x3 arg2) {
    Pair2_ ret = (Pair2_)0;
    ret.a = arg0;
    ret.s = arg1;
    ret.b = arg2;
    return ret;
}

void main_1()
{
    Frame2_ f_2 = (Frame2_)0;
    Pair2_ p = (Pair2_)0;
    float2 q = (float2)0;

    const Frame2_ _e9 = glint_at_frames(int(1));
    const Frame2_ _e12 = moved(_e9, (0.5).xx);
    f_2 = _e12;
    glint_std140_Pair2_ _e14 = uniforms.pair;
    const Pair2_ _e15 = glint_load_Pair2_(_e14);
    float4 _e26 = uniforms.loose[0];
    float2 _e27 = _e26.xy;
    float4 _e30 = uniforms.loose[1];
    float2 _e31 = _e30.xy;
    float2x2 _e39 = mul(float2x2(float2(_e27.x, _e27.y), float2(_e31.x, _e31.y)), float2x2(_e15.a[0].xy, _e15.a[1].xy));
    glint_std140_Pair2_ _e51 = uniforms.pair;
    const Pair2_ _e52 = glint_load_Pair2_(_e51);
    glint_std140_Pair2_ _e54 = uniforms.pair;
    const Pair2_ _e55 = glint_load_Pair2_(_e54);
    float4x2 _e67 = float4x2(_e55.b[0].xy, _e55.b[1].xy, _e55.b[2].xy, _e55.b[3].xy);
    p = ConstructPair2_(float2x3(float3(_e39[0].x, _e39[0].y, 0.0), float3(_e39[1].x, _e39[1].y, 0.0)), _e52.s, float4x3(float3(_e67[0].x, _e67[0].y, 0.0), float3(_e67[1].x, _e67[1].y, 0.0), float3(_e67[2].x, _e67[2].y, 1.0), float3(_e67[3].x, _e67[3].y, 0.0)));
    Frame2_ _e89 = f_2;
    float4 _e98 = vPosition_1;
    Frame2_ _e101 = f_2;
    Frame2_ _e104 = f_2;
    float4 _e115 = vPosition_1;
    float3 _e124 = f_2.pair[1][0];
    q = (((mul(_e98.xy, float2x2(_e89.rot[0].xy, _e89.rot[1].xy)) + _e101.t) + mul(_e115.xyz, float3x2(_e104.skew[0].xy, _e104.skew[1].xy, _e104.skew[2].xy))) + _e124.xy);
    float2 _e128 = q;
    Pair2_ _e129 = p;
    float2 _e138 = q;
    Pair2_ _e140 = p;
    float4 _e153 = vPosition_1;
    const Frame2_ _e159 = glint_at_frames(int(0));
    q = (_e128 + ((mul(_e138, float2x2(_e129.a[0].xy, _e129.a[1].xy)) + mul(_e153, float4x2(_e140.b[0].xy, _e140.b[1].xy, _e140.b[2].xy, _e140.b[3].xy))) + _e159.rot[1].xy));
    float2 _e166 = q;
    gl_Position = float4(_e166.x, _e166.y, 0.0, 1.0);
    float4 _e173 = gl_Position;
    float4 _e175 = gl_Position;
    gl_Position.z = ((_e173.z + _e175.w) * 0.5);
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
    float4 _e11 = gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e11);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.gl_Position };
    return vertexoutput_1;
}
