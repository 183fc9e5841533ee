#version 330 core
struct VertexOutput {
    vec2 vUV;
    vec4 gen_gl_Position;
};
vec2 aPosition_1 = vec2(0.0);

vec2 aUV_1 = vec2(0.0);

vec2 vUV = vec2(0.0);

vec4 gen_gl_Position = vec4(0.0);

layout(location = 0) in vec2 _p2vs_location0;
layout(location = 1) in vec2 _p2vs_location1;
smooth out vec2 _vs2fs_location0;

void main_1() {
    vec2 _e3 = aUV_1;
    vUV = _e3;
    vec2 _e5 = aPosition_1;
    gen_gl_Position = vec4(_e5.x, _e5.y, 0.0, 1.0);
    return;
}

void main() {
    vec2 aPosition = _p2vs_location0;
    vec2 aUV = _p2vs_location1;
    aPosition_1 = aPosition;
    aUV_1 = aUV;
    main_1();
    vec2 _e11 = vUV;
    vec4 _e13 = gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e11, _e13);
    _vs2fs_location0 = _tmp_return.vUV;
    gl_Position = _tmp_return.gen_gl_Position;
    return;
}

