#version 300 es

precision highp float;
precision highp int;

struct Uniforms {
    vec4 AmbientProduct;
    vec4 DiffuseProduct;
    vec4 SpecularProduct;
    mat4x4 ModelView;
    mat4x4 Projection;
    vec4 LightPosition;
    vec3 SpotDirection;
    float SpotCutoff;
    float SpotExponent;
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

void main_1() {
    vec3 pos = vec3(0.0);
    vec3 L = vec3(0.0);
    vec3 E = vec3(0.0);
    vec3 H = vec3(0.0);
    vec3 N = vec3(0.0);
    float cos_phi_spot = 0.0;
    float spot = 0.0;
    vec4 ambient = vec4(0.0);
    vec4 diffuse = vec4(0.0);
    vec4 specular = vec4(0.0);
    mat4x4 _e23 = uniforms.ModelView;
    vec4 _e24 = vPosition_1;
    pos = (_e23 * _e24).xyz;
    vec4 _e28 = uniforms.LightPosition;
    vec3 _e30 = pos;
    L = normalize((_e28.xyz - _e30));
    vec3 _e34 = pos;
    E = normalize(-(_e34));
    vec3 _e38 = L;
    vec3 _e39 = E;
    H = normalize((_e38 + _e39));
    mat4x4 _e43 = uniforms.ModelView;
    vec3 _e44 = vNormal_1;
    N = normalize((_e43 * vec4(_e44.x, _e44.y, _e44.z, 0.0))).xyz;
    vec3 _e54 = L;
    vec3 _e56 = uniforms.SpotDirection;
    cos_phi_spot = dot(-(_e54), normalize(_e56));
    float _e62 = cos_phi_spot;
    float _e63 = uniforms.SpotCutoff;
    if ((_e62 >= cos(_e63))) {
        float _e66 = cos_phi_spot;
        float _e69 = uniforms.SpotExponent;
        spot = pow(max(_e66, 0.0), _e69);
    }
    vec4 _e71 = uniforms.AmbientProduct;
    ambient = _e71;
    vec3 _e73 = L;
    vec3 _e74 = N;
    vec4 _e78 = uniforms.DiffuseProduct;
    diffuse = (max(dot(_e73, _e74), 0.0) * _e78);
    vec3 _e81 = N;
    vec3 _e82 = H;
    float _e86 = uniforms.Shininess;
    vec4 _e88 = uniforms.SpecularProduct;
    specular = (pow(max(dot(_e81, _e82), 0.0), _e86) * _e88);
    vec3 _e91 = L;
    vec3 _e92 = N;
    if ((dot(_e91, _e92) < 0.0)) {
        specular = vec4(0.0, 0.0, 0.0, 1.0);
    }
    mat4x4 _e102 = uniforms.Projection;
    mat4x4 _e103 = uniforms.ModelView;
    vec4 _e105 = vPosition_1;
    gen_gl_Position = ((_e102 * _e103) * _e105);
    vec4 _e107 = ambient;
    float _e108 = spot;
    vec4 _e109 = diffuse;
    vec4 _e110 = specular;
    color = (_e107 + (_e108 * (_e109 + _e110)));
    color.w = 1.0;
    return;
}

void main() {
    vec4 vPosition = _p2vs_location0;
    vec3 vNormal = _p2vs_location1;
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    vec4 _e31 = color;
    vec4 _e33 = gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e31, _e33);
    _vs2fs_location0 = _tmp_return.color;
    gl_Position = _tmp_return.gen_gl_Position;
    return;
}

