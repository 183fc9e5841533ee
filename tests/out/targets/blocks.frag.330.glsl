#version 330 core
struct Material {
    vec4 tint;
    float gain;
};
struct FragmentOutput {
    vec4 fragColor;
};
vec2 vUV_1 = vec2(0.0);

vec4 fragColor = vec4(0.0);

uniform sampler2D uTex;

layout(std140) uniform Material_block { Material material; };

smooth in vec2 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;

void main_1() {
    vec2 _e9 = vUV_1;
    vec4 _e10 = texture(uTex, vec2(_e9));
    Material _e11 = material;
    Material _e14 = material;
    fragColor = ((_e10 * _e11.tint) * _e14.gain);
    return;
}

void main() {
    vec2 vUV = _vs2fs_location0;
    vUV_1 = vUV;
    main_1();
    vec4 _e16 = fragColor;
    FragmentOutput _tmp_return = FragmentOutput(_e16);
    _fs2p_location0 = _tmp_return.fragColor;
    return;
}

