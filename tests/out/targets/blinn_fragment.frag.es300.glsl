#version 300 es

precision highp float;
precision highp int;

struct Uniforms {
    mat4x4 ModelView;
    mat4x4 Projection;
    vec4 LightPosition;
    vec4 AmbientProduct;
    vec4 DiffuseProduct;
    vec4 SpecularProduct;
    float Shininess;
};
struct FragmentOutput {
    vec4 fragColor;
};
vec4 fragColor = vec4(0.0);

vec3 fN_1 = vec3(0.0);

vec3 fE_1 = vec3(0.0);

vec3 fL_1 = vec3(0.0);

layout(std140) uniform Uniforms_block { Uniforms uniforms; };

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
smooth in vec3 _vs2fs_location2;
layout(location = 0) out vec4 _fs2p_location0;

void main_1() {
    vec3 N = vec3(0.0);
    vec3 E = vec3(0.0);
    vec3 L = vec3(0.0);
    vec3 H = vec3(0.0);
    vec4 ambient = vec4(0.0);
    float Kd = 0.0;
    vec4 diffuse = vec4(0.0);
    float Ks = 0.0;
    vec4 specular = vec4(0.0);
    vec3 _e18 = fN_1;
    N = normalize(_e18);
    vec3 _e21 = fE_1;
    E = normalize(_e21);
    vec3 _e24 = fL_1;
    L = normalize(_e24);
    vec3 _e27 = L;
    vec3 _e28 = E;
    H = normalize((_e27 + _e28));
    vec4 _e32 = uniforms.AmbientProduct;
    ambient = _e32;
    vec3 _e34 = L;
    vec3 _e35 = N;
    Kd = max(dot(_e34, _e35), 0.0);
    float _e40 = Kd;
    vec4 _e41 = uniforms.DiffuseProduct;
    diffuse = (_e40 * _e41);
    vec3 _e44 = N;
    vec3 _e45 = H;
    float _e49 = uniforms.Shininess;
    Ks = pow(max(dot(_e44, _e45), 0.0), _e49);
    float _e52 = Ks;
    vec4 _e53 = uniforms.SpecularProduct;
    specular = (_e52 * _e53);
    vec3 _e56 = L;
    vec3 _e57 = N;
    if ((dot(_e56, _e57) < 0.0)) {
        specular = vec4(0.0, 0.0, 0.0, 1.0);
    }
    vec4 _e66 = ambient;
    vec4 _e67 = diffuse;
    vec4 _e69 = specular;
    fragColor = ((_e66 + _e67) + _e69);
    fragColor.w = 1.0;
    return;
}

void main() {
    vec3 fN = _vs2fs_location0;
    vec3 fE = _vs2fs_location1;
    vec3 fL = _vs2fs_location2;
    fN_1 = fN;
    fE_1 = fE;
    fL_1 = fL;
    main_1();
    vec4 _e29 = fragColor;
    FragmentOutput _tmp_return = FragmentOutput(_e29);
    _fs2p_location0 = _tmp_return.fragColor;
    return;
}

