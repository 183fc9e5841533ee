#version 330 core
struct FragmentOutput {
    vec4 fragColor;
};
vec4 fragColor = vec4(0.0);

layout(location = 0) out vec4 _fs2p_location0;

void main_1() {
    fragColor = vec4(1.0);
    return;
}

void main() {
    main_1();
    vec4 _e3 = fragColor;
    FragmentOutput _tmp_return = FragmentOutput(_e3);
    _fs2p_location0 = _tmp_return.fragColor;
    return;
}

