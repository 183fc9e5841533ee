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
struct VertexOutput {
    vec3 fN;
    vec3 fE;
    vec3 fL;
    vec4 gen_gl_Position;
};
vec4 vPosition_1 = vec4(0.0);

vec3 vNormal_1 = vec3(0.0);

vec3 fN = vec3(0.0);

vec3 fE = vec3(0.0);

vec3 fL = vec3(0.0);

layout(std140) uniform Uniforms_block { Uniforms uniforms; };

vec4 gen_gl_Position = vec4(0.0);

layout(location = 0) in vec4 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
smooth out vec3 _vs2fs_location0;
smooth out vec3 _vs2fs_location1;
smooth out vec3 _vs2fs_location2;

void main_1() {
    vec3 pos = vec3(0.0);
    mat4x4 _e19 = uniforms.ModelView;
    vec4 _e20 = vPosition_1;
    pos = (_e19 * _e20).xyz;
    mat4x4 _e24 = uniforms.ModelView;
    vec3 _e25 = vNormal_1;
    fN = (_e24 * vec4(_e25.x, _e25.y, _e25.z, 0.0)).xyz;
    vec3 _e33 = pos;
    fE = -(_e33);
    vec4 _e35 = uniforms.LightPosition;
    vec3 _e37 = pos;
    fL = (_e35.xyz - _e37);
    mat4x4 _e40 = uniforms.Projection;
    mat4x4 _e41 = uniforms.ModelView;
    vec4 _e43 = vPosition_1;
    gen_gl_Position = ((_e40 * _e41) * _e43);
    return;
}

void main() {
    vec4 vPosition = _p2vs_location0;
    vec3 vNormal = _p2vs_location1;
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    vec3 _e29 = fN;
    vec3 _e31 = fE;
    vec3 _e33 = fL;
    vec4 _e35 = gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e29, _e31, _e33, _e35);
    _vs2fs_location0 = _tmp_return.fN;
    _vs2fs_location1 = _tmp_return.fE;
    _vs2fs_location2 = _tmp_return.fL;
    gl_Position = _tmp_return.gen_gl_Position;
    return;
}

