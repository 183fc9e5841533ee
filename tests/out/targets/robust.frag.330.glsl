#version 330 core
struct FragmentOutput {
    vec4 fragColor;
};
vec4 fragColor = vec4(0.0);

vec4 color_1 = vec4(0.0);

smooth in vec4 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;

void main_1() {
    vec4 _e2 = color_1;
    fragColor = _e2;
    return;
}

void main() {
    vec4 color = _vs2fs_location0;
    color_1 = color;
    main_1();
    vec4 _e7 = fragColor;
    FragmentOutput _tmp_return = FragmentOutput(_e7);
    _fs2p_location0 = _tmp_return.fragColor;
    return;
}

