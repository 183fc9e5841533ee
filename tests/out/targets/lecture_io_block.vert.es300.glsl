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
    vec4 Shading_color;
    vec4 gen_gl_Position;
};
vec4 vPosition_1 = vec4(0.0);

vec3 vNormal_1 = vec3(0.0);

vec4 Shading_color = vec4(0.0);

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
    vec3 _e32 = L;
    vec3 _e33 = E;
    H = normalize((_e32 + _e33));
    mat4x4 _e37 = uniforms.ModelView;
    vec3 _e38 = vNormal_1;
    N = normalize((_e37 * vec4(_e38.x, _e38.y, _e38.z, 0.0))).xyz;
    vec4 _e48 = uniforms.AmbientProduct;
    ambient = _e48;
    vec3 _e50 = L;
    vec3 _e51 = N;
    cos_theta = max(dot(_e50, _e51), 0.0);
    float _e56 = cos_theta;
    vec4 _e57 = uniforms.DiffuseProduct;
    diffuse = (_e56 * _e57);
    vec3 _e60 = N;
    vec3 _e61 = H;
    float _e65 = uniforms.Shininess;
    cos_phi = pow(max(dot(_e60, _e61), 0.0), _e65);
    float _e68 = cos_phi;
    vec4 _e69 = uniforms.SpecularProduct;
    specular = (_e68 * _e69);
    vec3 _e72 = L;
    vec3 _e73 = N;
    if ((dot(_e72, _e73) < 0.0)) {
        specular = vec4(0.0, 0.0, 0.0, 1.0);
    }
    mat4x4 _e83 = uniforms.Projection;
    mat4x4 _e84 = uniforms.ModelView;
    vec4 _e86 = vPosition_1;
    gen_gl_Position = ((_e83 * _e84) * _e86);
    vec4 _e88 = ambient;
    vec4 _e89 = diffuse;
    vec4 _e91 = specular;
    Shading_color = ((_e88 + _e89) + _e91);
    Shading_color.w = 1.0;
    return;
}

void main() {
    vec4 vPosition = _p2vs_location0;
    vec3 vNormal = _p2vs_location1;
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    vec4 _e25 = Shading_color;
    vec4 _e27 = gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e25, _e27);
    _vs2fs_location0 = _tmp_return.Shading_color;
    gl_Position = _tmp_return.gen_gl_Position;
    return;
}

