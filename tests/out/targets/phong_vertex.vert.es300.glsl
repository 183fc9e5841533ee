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
    vec3 N = vec3(0.0);
    vec3 R = vec3(0.0);
    vec4 ambient = vec4(0.0);
    float cos_theta = 0.0;
    vec4 diffuse = vec4(0.0);
    float cos_phi = 0.0;
    vec4 specular = vec4(0.0);
    mat4x4 _e17 = uniforms.ModelView;
    vec4 _e18 = vPosition_1;
    pos = (_e17 * _e18).xyz;
    vec4 _e22 = uniforms.LightPosition;
    vec3 _e24 = pos;
    L = normalize((_e22.xyz - _e24));
    vec3 _e28 = pos;
    E = normalize(-(_e28));
    mat4x4 _e32 = uniforms.ModelView;
    vec3 _e33 = vNormal_1;
    N = normalize((_e32 * vec4(_e33.x, _e33.y, _e33.z, 0.0))).xyz;
    vec3 _e44 = L;
    vec3 _e45 = N;
    vec3 _e48 = N;
    vec3 _e50 = L;
    R = (((2.0 * dot(_e44, _e45)) * _e48) - _e50);
    vec4 _e53 = uniforms.AmbientProduct;
    ambient = _e53;
    vec3 _e55 = L;
    vec3 _e56 = N;
    cos_theta = max(dot(_e55, _e56), 0.0);
    float _e61 = cos_theta;
    vec4 _e62 = uniforms.DiffuseProduct;
    diffuse = (_e61 * _e62);
    vec3 _e65 = R;
    vec3 _e66 = E;
    float _e70 = uniforms.Shininess;
    cos_phi = pow(max(dot(_e65, _e66), 0.0), _e70);
    float _e73 = cos_phi;
    vec4 _e74 = uniforms.SpecularProduct;
    specular = (_e73 * _e74);
    vec3 _e77 = L;
    vec3 _e78 = N;
    if ((dot(_e77, _e78) < 0.0)) {
        specular = vec4(0.0, 0.0, 0.0, 1.0);
    }
    mat4x4 _e88 = uniforms.Projection;
    mat4x4 _e89 = uniforms.ModelView;
    vec4 _e91 = vPosition_1;
    gen_gl_Position = ((_e88 * _e89) * _e91);
    vec4 _e93 = ambient;
    vec4 _e94 = diffuse;
    vec4 _e96 = specular;
    color = ((_e93 + _e94) + _e96);
    color.w = 1.0;
    return;
}

void main() {
    vec4 vPosition = _p2vs_location0;
    vec3 vNormal = _p2vs_location1;
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    vec4 _e25 = color;
    vec4 _e27 = gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e25, _e27);
    _vs2fs_location0 = _tmp_return.color;
    gl_Position = _tmp_return.gen_gl_Position;
    return;
}

