#version 330 core
struct Uniforms {
    int uPick;
};
struct FragmentOutput {
    vec4 fragColor;
};
uniform sampler2D _group_0_binding_1;

uniform sampler2D _group_0_binding_3;

uniform sampler2D _group_0_binding_5;

uniform sampler2D uRect;

layout(std140) uniform Uniforms_block { Uniforms uniforms; };

vec2 vUV_1 = vec2(0.0);

vec4 fragColor = vec4(0.0);

smooth in vec2 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;

vec2 glint_rect_coord(vec2 p, vec2 size) {
    vec2 p_1 = vec2(0.0);
    vec2 size_1 = vec2(0.0);
    p_1 = p;
    size_1 = size;
    vec2 _e4 = p_1;
    vec2 _e5 = size_1;
    return (_e4 / _e5);
}

vec3 glint_rect_coord_1(vec3 p_2, vec2 size_2) {
    vec3 p_3 = vec3(0.0);
    vec2 size_3 = vec2(0.0);
    p_3 = p_2;
    size_3 = size_2;
    vec3 _e4 = p_3;
    vec2 _e6 = size_3;
    vec2 _e7 = (_e4.xy / _e6);
    vec3 _e8 = p_3;
    return vec3(_e7.x, _e7.y, _e8.z);
}

vec4 glint_rect_coord_2(vec4 p_4, vec2 size_4) {
    vec4 p_5 = vec4(0.0);
    vec2 size_5 = vec2(0.0);
    p_5 = p_4;
    size_5 = size_4;
    vec4 _e4 = p_5;
    vec2 _e6 = size_5;
    vec2 _e7 = (_e4.xy / _e6);
    vec4 _e8 = p_5;
    vec2 _e9 = _e8.zw;
    return vec4(_e7.x, _e7.y, _e9.x, _e9.y);
}

void main_1() {
    vec4 local = vec4(0.0);
    vec4 local_1 = vec4(0.0);
    vec2 _e12 = vUV_1;
    if ((_e12.y < 0.5)) {
        {
            int _e16 = uniforms.uPick;
            if ((int(_e16) == 0)) {
                vec4 _e22 = texture(_group_0_binding_1, vec2(vec2(0.5)));
                local_1 = _e22;
            } else {
                int _e23 = uniforms.uPick;
                if ((int(_e23) == 1)) {
                    vec4 _e29 = texture(_group_0_binding_3, vec2(vec2(0.5)));
                    local = _e29;
                } else {
                    vec4 _e32 = texture(_group_0_binding_5, vec2(vec2(0.5)));
                    local = _e32;
                }
                vec4 _e34 = local;
                local_1 = _e34;
            }
            vec4 _e36 = local_1;
            fragColor = _e36;
            return;
        }
    } else {
        {
            vec2 _e37 = vUV_1;
            vec2 _e50 = glint_rect_coord(vec2((floor((_e37.x * 4.0)) + 0.5), 0.5), vec2(ivec2(uvec2(textureSize(uRect, 0).xy))));
            vec4 _e51 = texture(uRect, vec2(_e50));
            fragColor = _e51;
            return;
        }
    }
}

void main() {
    vec2 vUV = _vs2fs_location0;
    vUV_1 = vUV;
    main_1();
    vec4 _e25 = fragColor;
    FragmentOutput _tmp_return = FragmentOutput(_e25);
    _fs2p_location0 = _tmp_return.fragColor;
    return;
}

