#version 330 core
struct Uniforms {
    vec4 AmbientProduct;
    vec4 DiffuseProduct;
    vec4 SpecularProduct;
    mat4x4 ModelView;
    mat3x3 NormalMatrix;
    mat4x4 Projection;
    vec4 LightPosition;
    float Shininess;
};
struct VertexOutput {
    vec4 color;
    vec4 gen_gl_Position;
};
vec4 vPosition_1 = vec4(0.0);

vec3 vNormal_1 = vec3(0.0);

vec4 color = vec4(0.0);

layout(std140) uniform Uniforms_block { Uniforms uniforms; };

vec4 gen_gl_Position = vec4(0.0);

layout(location = 0) in vec4 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
smooth out vec4 _vs2fs_location0;

vec3 safe_normalize(vec3 v, vec3 fallback) {
    vec3 v_1 = vec3(0.0);
    vec3 fallback_1 = vec3(0.0);
    float m = 0.0;
    v_1 = v;
    fallback_1 = fallback;
    vec3 _e23 = v_1;
    vec3 _e26 = v_1;
    vec3 _e29 = v_1;
    m = max(abs(_e23.x), max(abs(_e26.y), abs(_e29.z)));
    float _e35 = m;
    if (!((_e35 > 0.0))) {
        vec3 _e39 = fallback_1;
        return _e39;
    }
    vec3 _e40 = v_1;
    float _e41 = m;
    v_1 = (_e40 / vec3(_e41));
    vec3 _e44 = v_1;
    vec3 _e45 = v_1;
    vec3 _e46 = v_1;
    return (_e44 * inversesqrt(dot(_e45, _e46)));
}

void main_1() {
    vec3 pos = vec3(0.0);
    vec3 L = vec3(0.0);
    vec3 E = vec3(0.0);
    vec3 N = vec3(0.0);
    float nl = 0.0;
    float nv = 0.0;
    vec4 c = vec4(0.0);
    vec3 h = vec3(0.0);
    float nh = 0.0;
    float local = 0.0;
    float local_1 = 0.0;
    float s = 0.0;
    mat4x4 _e19 = uniforms.ModelView;
    vec4 _e20 = vPosition_1;
    pos = (_e19 * _e20).xyz;
    vec4 _e24 = uniforms.LightPosition;
    vec4 _e26 = uniforms.LightPosition;
    vec3 _e28 = pos;
    vec3 _e33 = safe_normalize((_e24.xyz - (_e26.w * _e28)), vec3(0.0));
    L = _e33;
    vec3 _e35 = pos;
    vec3 _e41 = safe_normalize(-(_e35), vec3(0.0, 0.0, 1.0));
    E = _e41;
    mat3x3 _e43 = uniforms.NormalMatrix;
    vec3 _e44 = vNormal_1;
    vec3 _e48 = safe_normalize((_e43 * _e44), vec3(0.0));
    N = _e48;
    vec3 _e50 = N;
    vec3 _e51 = L;
    nl = dot(_e50, _e51);
    vec3 _e54 = N;
    vec3 _e55 = E;
    nv = dot(_e54, _e55);
    vec4 _e58 = uniforms.AmbientProduct;
    c = _e58;
    float _e60 = nl;
    if ((_e60 > 0.0)) {
        {
            vec4 _e63 = c;
            float _e64 = nl;
            vec4 _e65 = uniforms.DiffuseProduct;
            c = (_e63 + (_e64 * _e65));
            vec3 _e68 = L;
            vec3 _e69 = E;
            h = (_e68 + _e69);
            float _e72 = nv;
            vec3 _e75 = h;
            vec3 _e76 = h;
            if (((_e72 > 0.0) && (dot(_e75, _e76) > 1e-12))) {
                {
                    vec3 _e81 = N;
                    vec3 _e82 = h;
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
                    vec4 _e105 = c;
                    float _e106 = s;
                    vec4 _e107 = uniforms.SpecularProduct;
                    c = (_e105 + (_e106 * _e107));
                }
            }
        }
    }
    mat4x4 _e111 = uniforms.Projection;
    mat4x4 _e112 = uniforms.ModelView;
    vec4 _e114 = vPosition_1;
    gen_gl_Position = ((_e111 * _e112) * _e114);
    vec4 _e116 = c;
    vec3 _e117 = _e116.xyz;
    color = vec4(_e117.x, _e117.y, _e117.z, 1.0);
    return;
}

void main() {
    vec4 vPosition = _p2vs_location0;
    vec3 vNormal = _p2vs_location1;
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    vec4 _e27 = color;
    vec4 _e29 = gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e27, _e29);
    _vs2fs_location0 = _tmp_return.color;
    gl_Position = _tmp_return.gen_gl_Position;
    return;
}

