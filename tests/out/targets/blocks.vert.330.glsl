#version 330 core
struct Uniforms {
    vec2 uScale;
};
struct Transform {
    vec2 offset;
};
struct VertexOutput {
    vec2 vUV;
    vec4 gen_gl_Position;
};
vec2 aPosition_1 = vec2(0.0);

vec2 aUV_1 = vec2(0.0);

vec2 vUV = vec2(0.0);

layout(std140) uniform Uniforms_block { Uniforms uniforms; };

layout(std140) uniform Transform_block { Transform _group_0_binding_1; };

vec4 gen_gl_Position = vec4(0.0);

layout(location = 0) in vec2 _p2vs_location0;
layout(location = 1) in vec2 _p2vs_location1;
smooth out vec2 _vs2fs_location0;

void main_1() {
    vec2 _e7 = aUV_1;
    vUV = _e7;
    vec2 _e9 = aPosition_1;
    vec2 _e10 = uniforms.uScale;
    vec2 _e12 = _group_0_binding_1.offset;
    vec2 _e13 = ((_e9 * _e10) + _e12);
    gen_gl_Position = vec4(_e13.x, _e13.y, 0.0, 1.0);
    return;
}

void main() {
    vec2 aPosition = _p2vs_location0;
    vec2 aUV = _p2vs_location1;
    aPosition_1 = aPosition;
    aUV_1 = aUV;
    main_1();
    vec2 _e15 = vUV;
    vec4 _e17 = gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e15, _e17);
    _vs2fs_location0 = _tmp_return.vUV;
    gl_Position = _tmp_return.gen_gl_Position;
    return;
}

