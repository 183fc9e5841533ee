#version 330 core
struct Frame2_ {
    mat2x3 rot;
    vec2 t;
    mat3x3 skew;
    mat2x3 pair[2];
};
struct Pair2_ {
    mat2x3 a;
    float s;
    mat4x3 b;
};
struct glint_std140_Frame2_ {
    vec4 rot[2];
    vec2 t;
    vec4 skew[3];
    vec4 pair[4];
};
struct glint_std140_Pair2_ {
    vec4 a[2];
    float s;
    vec4 b[4];
};
struct Uniforms {
    glint_std140_Frame2_ frames[2];
    glint_std140_Pair2_ pair;
    vec4 loose[2];
};
struct VertexOutput {
    vec4 gen_gl_Position;
};
vec4 vPosition_1 = vec4(0.0);

layout(std140) uniform Uniforms_block { Uniforms uniforms; };

vec4 gen_gl_Position = vec4(0.0);

layout(location = 0) in vec4 _p2vs_location0;

Frame2_ glint_load_Frame2_(glint_std140_Frame2_ v) {
    glint_std140_Frame2_ v_1 = glint_std140_Frame2_(vec4[2](vec4(0.0), vec4(0.0)), vec2(0.0), vec4[3](vec4(0.0), vec4(0.0), vec4(0.0)), vec4[4](vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0)));
    Frame2_ r = Frame2_(mat2x3(0.0), vec2(0.0), mat3x3(0.0), mat2x3[2](mat2x3(0.0), mat2x3(0.0)));
    v_1 = v;
    vec4 _e8 = v_1.rot[0];
    vec2 _e9 = _e8.xy;
    vec4 _e13 = v_1.rot[1];
    vec2 _e14 = _e13.xy;
    mat2x2 _e21 = mat2x2(vec2(_e9.x, _e9.y), vec2(_e14.x, _e14.y));
    r.rot = mat2x3(vec3(_e21[0].x, _e21[0].y, 0.0), vec3(_e21[1].x, _e21[1].y, 0.0));
    glint_std140_Frame2_ _e34 = v_1;
    r.t = _e34.t;
    vec4 _e40 = v_1.skew[0];
    vec2 _e41 = _e40.xy;
    vec4 _e45 = v_1.skew[1];
    vec2 _e46 = _e45.xy;
    vec4 _e50 = v_1.skew[2];
    vec2 _e51 = _e50.xy;
    mat3x2 _e61 = mat3x2(vec2(_e41.x, _e41.y), vec2(_e46.x, _e46.y), vec2(_e51.x, _e51.y));
    r.skew = mat3x3(vec3(_e61[0].x, _e61[0].y, 0.0), vec3(_e61[1].x, _e61[1].y, 0.0), vec3(_e61[2].x, _e61[2].y, 1.0));
    vec4 _e87 = v_1.pair[0];
    vec2 _e88 = _e87.xy;
    vec4 _e96 = v_1.pair[1];
    vec2 _e97 = _e96.xy;
    mat2x2 _e104 = mat2x2(vec2(_e88.x, _e88.y), vec2(_e97.x, _e97.y));
    r.pair[0] = mat2x3(vec3(_e104[0].x, _e104[0].y, 0.0), vec3(_e104[1].x, _e104[1].y, 0.0));
    vec4 _e126 = v_1.pair[2];
    vec2 _e127 = _e126.xy;
    vec4 _e135 = v_1.pair[3];
    vec2 _e136 = _e135.xy;
    mat2x2 _e143 = mat2x2(vec2(_e127.x, _e127.y), vec2(_e136.x, _e136.y));
    r.pair[1] = mat2x3(vec3(_e143[0].x, _e143[0].y, 0.0), vec3(_e143[1].x, _e143[1].y, 0.0));
    Frame2_ _e155 = r;
    return _e155;
}

Pair2_ glint_load_Pair2_(glint_std140_Pair2_ v_2) {
    glint_std140_Pair2_ v_3 = glint_std140_Pair2_(vec4[2](vec4(0.0), vec4(0.0)), 0.0, vec4[4](vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0)));
    Pair2_ r_1 = Pair2_(mat2x3(0.0), 0.0, mat4x3(0.0));
    v_3 = v_2;
    vec4 _e8 = v_3.a[0];
    vec2 _e9 = _e8.xy;
    vec4 _e13 = v_3.a[1];
    vec2 _e14 = _e13.xy;
    mat2x2 _e21 = mat2x2(vec2(_e9.x, _e9.y), vec2(_e14.x, _e14.y));
    r_1.a = mat2x3(vec3(_e21[0].x, _e21[0].y, 0.0), vec3(_e21[1].x, _e21[1].y, 0.0));
    glint_std140_Pair2_ _e34 = v_3;
    r_1.s = _e34.s;
    vec4 _e40 = v_3.b[0];
    vec2 _e41 = _e40.xy;
    vec4 _e45 = v_3.b[1];
    vec2 _e46 = _e45.xy;
    vec4 _e50 = v_3.b[2];
    vec2 _e51 = _e50.xy;
    vec4 _e55 = v_3.b[3];
    vec2 _e56 = _e55.xy;
    mat4x2 _e69 = mat4x2(vec2(_e41.x, _e41.y), vec2(_e46.x, _e46.y), vec2(_e51.x, _e51.y), vec2(_e56.x, _e56.y));
    r_1.b = mat4x3(vec3(_e69[0].x, _e69[0].y, 0.0), vec3(_e69[1].x, _e69[1].y, 0.0), vec3(_e69[2].x, _e69[2].y, 1.0), vec3(_e69[3].x, _e69[3].y, 0.0));
    Pair2_ _e89 = r_1;
    return _e89;
}

Frame2_ glint_at_frames(int i) {
    int i_1 = 0;
    i_1 = i;
    int _e9 = i_1;
    glint_std140_Frame2_ _e11 = uniforms.frames[_e9];
    Frame2_ _e12 = glint_load_Frame2_(_e11);
    return _e12;
}

Frame2_ moved(Frame2_ f, vec2 by) {
    Frame2_ f_1 = Frame2_(mat2x3(0.0), vec2(0.0), mat3x3(0.0), mat2x3[2](mat2x3(0.0), mat2x3(0.0)));
    vec2 by_1 = vec2(0.0);
    f_1 = f;
    by_1 = by;
    Frame2_ _e12 = f_1;
    vec2 _e14 = by_1;
    f_1.t = (_e12.t + _e14);
    vec3 _e22 = f_1.rot[1];
    vec2 _e24 = by_1;
    vec2 _e26 = vec2((_e22.xy + _e24));
    f_1.rot[1] = vec3(_e26.x, _e26.y, 0.0);
    Frame2_ _e31 = f_1;
    return _e31;
}

void main_1() {
    Frame2_ f_2 = Frame2_(mat2x3(0.0), vec2(0.0), mat3x3(0.0), mat2x3[2](mat2x3(0.0), mat2x3(0.0)));
    Pair2_ p = Pair2_(mat2x3(0.0), 0.0, mat4x3(0.0));
    vec2 q = vec2(0.0);
    Frame2_ _e9 = glint_at_frames(1);
    Frame2_ _e12 = moved(_e9, vec2(0.5));
    f_2 = _e12;
    glint_std140_Pair2_ _e14 = uniforms.pair;
    Pair2_ _e15 = glint_load_Pair2_(_e14);
    vec4 _e26 = uniforms.loose[0];
    vec2 _e27 = _e26.xy;
    vec4 _e30 = uniforms.loose[1];
    vec2 _e31 = _e30.xy;
    mat2x2 _e39 = (mat2x2(_e15.a[0].xy, _e15.a[1].xy) * mat2x2(vec2(_e27.x, _e27.y), vec2(_e31.x, _e31.y)));
    glint_std140_Pair2_ _e51 = uniforms.pair;
    Pair2_ _e52 = glint_load_Pair2_(_e51);
    glint_std140_Pair2_ _e54 = uniforms.pair;
    Pair2_ _e55 = glint_load_Pair2_(_e54);
    mat4x2 _e67 = mat4x2(_e55.b[0].xy, _e55.b[1].xy, _e55.b[2].xy, _e55.b[3].xy);
    p = Pair2_(mat2x3(vec3(_e39[0].x, _e39[0].y, 0.0), vec3(_e39[1].x, _e39[1].y, 0.0)), _e52.s, mat4x3(vec3(_e67[0].x, _e67[0].y, 0.0), vec3(_e67[1].x, _e67[1].y, 0.0), vec3(_e67[2].x, _e67[2].y, 1.0), vec3(_e67[3].x, _e67[3].y, 0.0)));
    Frame2_ _e89 = f_2;
    vec4 _e98 = vPosition_1;
    Frame2_ _e101 = f_2;
    Frame2_ _e104 = f_2;
    vec4 _e115 = vPosition_1;
    vec3 _e124 = f_2.pair[1][0];
    q = ((((mat2x2(_e89.rot[0].xy, _e89.rot[1].xy) * _e98.xy) + _e101.t) + (mat3x2(_e104.skew[0].xy, _e104.skew[1].xy, _e104.skew[2].xy) * _e115.xyz)) + _e124.xy);
    vec2 _e128 = q;
    Pair2_ _e129 = p;
    vec2 _e138 = q;
    Pair2_ _e140 = p;
    vec4 _e153 = vPosition_1;
    Frame2_ _e159 = glint_at_frames(0);
    q = (_e128 + (((mat2x2(_e129.a[0].xy, _e129.a[1].xy) * _e138) + (mat4x2(_e140.b[0].xy, _e140.b[1].xy, _e140.b[2].xy, _e140.b[3].xy) * _e153)) + _e159.rot[1].xy));
    vec2 _e166 = q;
    gen_gl_Position = vec4(_e166.x, _e166.y, 0.0, 1.0);
    return;
}

void main() {
    vec4 vPosition = _p2vs_location0;
    vPosition_1 = vPosition;
    main_1();
    vec4 _e11 = gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e11);
    gl_Position = _tmp_return.gen_gl_Position;
    return;
}

