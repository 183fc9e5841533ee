#version 300 es

precision highp float;
precision highp int;

struct Uniforms {
    float Shininess;
    vec3 LightDirection;
    vec4 Tint;
    int Count;
    uint Enabled;
    float NoDefault;
};
struct VertexOutput {
    vec4 gen_gl_Position;
};
vec4 vPosition_1 = vec4(0.0);

layout(std140) uniform Uniforms_block { Uniforms uniforms; };

vec4 gen_gl_Position = vec4(0.0);

layout(location = 0) in vec4 _p2vs_location0;

void main_1() {
    float local = 0.0;
    float on = 0.0;
    uint _e13 = uniforms.Enabled;
    if ((_e13 != 0u)) {
        local = 1.0;
    } else {
        local = 0.0;
    }
    float _e19 = local;
    on = _e19;
    vec4 _e22 = vPosition_1;
    float _e23 = uniforms.Shininess;
    int _e25 = uniforms.Count;
    float _e28 = on;
    vec3 _e30 = uniforms.LightDirection;
    float _e31 = uniforms.NoDefault;
    vec4 _e36 = uniforms.Tint;
    gen_gl_Position = ((((_e22 * _e23) * float(_e25)) * _e28) + (vec4(_e30.x, _e30.y, _e30.z, _e31) * _e36));
    return;
}

void main() {
    vec4 vPosition = _p2vs_location0;
    vPosition_1 = vPosition;
    main_1();
    vec4 _e17 = gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e17);
    gl_Position = _tmp_return.gen_gl_Position;
    return;
}

