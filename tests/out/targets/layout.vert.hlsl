struct Inner {
    float2 uv;
    float w;
    int _end_pad_0;
};

struct Outer {
    float3 p;
    int _pad1_0;
    Inner inner;
    float tail;
    int _end_pad_0;
    int _end_pad_1;
    int _end_pad_2;
};

struct Lone {
    float s;
};

struct glint_std140_Inner {
    float2 uv;
    float w;
    int _end_pad_0;
};

struct glint_std140_Outer {
    float3 p;
    int _pad1_0;
    glint_std140_Inner inner;
    float tail;
    int _end_pad_0;
    int _end_pad_1;
    int _end_pad_2;
};

struct glint_std140_Lone {
    float s;
    float glint_pad0_;
    float glint_pad1_;
    float glint_pad2_;
};

struct Uniforms {
    float3 a3_;
    float afterA3_;
    float3 b3_;
    int _pad3_0;
    float3 c3_;
    int _pad4_0;
    float4 w4_[4];
    float4 uv3_[3];
    float4 m2_[2];
    row_major float3x3 m3_;
    int _pad8_0;
    float4 m32_[3];
    glint_std140_Inner one;
    glint_std140_Inner two[2];
    uint flag;
    int _pad12_0;
    int2 iv2_;
    uint u1_;
    int _pad14_0;
    int _pad14_1;
    int _pad14_2;
    glint_std140_Outer nested;
    float beforeLone;
    float glint_pad0_;
    float glint_pad1_;
    float glint_pad2_;
    glint_std140_Lone lone;
    float afterLone;
    float glint_pad3_;
    float glint_pad4_;
    float glint_pad5_;
    glint_std140_Lone lones[2];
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

Inner glint_load_Inner(glint_std140_Inner v)
{
    glint_std140_Inner v_1 = (glint_std140_Inner)0;
    Inner r = (Inner)0;

    v_1 = v;
    glint_std140_Inner _e5 = v_1;
    r.uv = _e5.uv;
    glint_std140_Inner _e8 = v_1;
    r.w = _e8.w;
    Inner _e10 = r;
    const Inner inner = _e10;
    return inner;
}

Outer glint_load_Outer(glint_std140_Outer v_2)
{
    glint_std140_Outer v_3 = (glint_std140_Outer)0;
    Outer r_1 = (Outer)0;

    v_3 = v_2;
    glint_std140_Outer _e5 = v_3;
    r_1.p = _e5.p;
    glint_std140_Outer _e8 = v_3;
    const Inner _e10 = glint_load_Inner(_e8.inner);
    r_1.inner = _e10;
    glint_std140_Outer _e12 = v_3;
    r_1.tail = _e12.tail;
    Outer _e14 = r_1;
    const Outer outer = _e14;
    return outer;
}

Lone glint_load_Lone(glint_std140_Lone v_4)
{
    glint_std140_Lone v_5 = (glint_std140_Lone)0;
    Lone r_2 = (Lone)0;

    v_5 = v_4;
    glint_std140_Lone _e5 = v_5;
    r_2.s = _e5.s;
    Lone _e7 = r_2;
    const Lone lone = _e7;
    return lone;
}

float glint_at_w4_(int i)
{
    int i_1 = (int)0;

    i_1 = i;
    int _e53 = i_1;
    float4 _e55 = uniforms.w4_[_e53];
    return _e55.x;
}

float2 glint_at_uv3_(int i_2)
{
    int i_3 = (int)0;

    i_3 = i_2;
    int _e53 = i_3;
    float4 _e55 = uniforms.uv3_[_e53];
    return _e55.xy;
}

Inner glint_at_two(int i_4)
{
    int i_5 = (int)0;

    i_5 = i_4;
    int _e53 = i_5;
    glint_std140_Inner _e55 = uniforms.two[_e53];
    const Inner _e56 = glint_load_Inner(_e55);
    const Inner inner_1 = _e56;
    return inner_1;
}

Lone glint_at_lones(int i_6)
{
    int i_7 = (int)0;

    i_7 = i_6;
    int _e53 = i_7;
    glint_std140_Lone _e55 = uniforms.lones[_e53];
    const Lone _e56 = glint_load_Lone(_e55);
    const Lone lone_1 = _e56;
    return lone_1;
}

void main_1()
{
    float s = (float)0;
    float local = (float)0;

    float _e51 = uniforms.afterA3_;
    float3 _e52 = uniforms.a3_;
    float3 _e55 = uniforms.b3_;
    float3 _e58 = uniforms.c3_;
    const float _e63 = glint_at_w4_(int(1));
    const float2 _e67 = glint_at_uv3_(int(2));
    float4 _e73 = uniforms.m2_[0];
    float2 _e74 = _e73.xy;
    float4 _e77 = uniforms.m2_[1];
    float2 _e78 = _e77.xy;
    float3 _e91 = uniforms.m3_[2];
    float4 _e97 = uniforms.m32_[0];
    float2 _e98 = _e97.xy;
    float4 _e101 = uniforms.m32_[1];
    float2 _e102 = _e101.xy;
    float4 _e105 = uniforms.m32_[2];
    float2 _e106 = _e105.xy;
    s = ((((((((_e51 + _e52.x) + _e55.y) + _e58.z) + _e63) + _e67.y) + float2x2(float2(_e74.x, _e74.y), float2(_e78.x, _e78.y))[1].x) + _e91.z) + float3x2(float2(_e98.x, _e98.y), float2(_e102.x, _e102.y), float2(_e106.x, _e106.y))[2].y);
    float _e121 = s;
    glint_std140_Inner _e122 = uniforms.one;
    const Inner _e123 = glint_load_Inner(_e122);
    const Inner _e127 = glint_at_two(int(1));
    uint _e131 = uniforms.flag;
    if ((_e131 != 0u)) {
        local = 1.0;
    } else {
        local = 0.0;
    }
    float _e137 = local;
    int2 _e139 = uniforms.iv2_;
    uint _e143 = uniforms.u1_;
    s = (_e121 + ((((_e123.w + _e127.uv.x) + _e137) + float(_e139.y)) + float(_e143)));
    float _e147 = s;
    glint_std140_Outer _e148 = uniforms.nested;
    const Outer _e149 = glint_load_Outer(_e148);
    glint_std140_Outer _e152 = uniforms.nested;
    const Outer _e153 = glint_load_Outer(_e152);
    glint_std140_Outer _e157 = uniforms.nested;
    const Outer _e158 = glint_load_Outer(_e157);
    s = (_e147 + ((_e149.p.x + _e153.inner.w) + _e158.tail));
    float _e162 = s;
    float _e163 = uniforms.beforeLone;
    glint_std140_Lone _e164 = uniforms.lone;
    const Lone _e165 = glint_load_Lone(_e164);
    float _e168 = uniforms.afterLone;
    const Lone _e172 = glint_at_lones(int(1));
    s = (_e162 + (((_e163 + _e165.s) + _e168) + _e172.s));
    float4 _e177 = vPosition_1;
    float _e178 = s;
    gl_Position = (_e177 * _e178);
    float4 _e181 = gl_Position;
    float4 _e183 = gl_Position;
    gl_Position.z = ((_e181.z + _e183.w) * 0.5);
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
    float4 _e55 = gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e55);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.gl_Position };
    return vertexoutput_1;
}
