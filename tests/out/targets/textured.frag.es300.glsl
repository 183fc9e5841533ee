#version 300 es

precision highp float;
precision highp int;

struct Uniforms {
    vec2 uScale;
    vec4 uTint;
};
struct FragmentOutput {
    vec4 fragColor;
};
vec4 fragColor = vec4(0.0);

vec2 vUV_1 = vec2(0.0);

uniform highp sampler2D uTex;

layout(std140) uniform Uniforms_block { Uniforms uniforms; };

smooth in vec2 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;

void main_1() {
    vec2 _e8 = vUV_1;
    vec4 _e9 = texture(uTex, vec2(_e8));
    vec4 _e10 = uniforms.uTint;
    fragColor = (_e9 * _e10);
    return;
}

void main() {
    vec2 vUV = _vs2fs_location0;
    vUV_1 = vUV;
    main_1();
    vec4 _e15 = fragColor;
    FragmentOutput _tmp_return = FragmentOutput(_e15);
    _fs2p_location0 = _tmp_return.fragColor;
    return;
}

