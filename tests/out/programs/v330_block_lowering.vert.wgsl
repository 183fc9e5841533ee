struct Skin {
    bones: array<mat4x4<f32>, 2>,
    weights: array<vec4<f32>, 3>,
    enabled: u32,
    uvRotation: array<vec4<f32>, 2>,
    uvOffsets: array<vec4<f32>, 2>,
}

struct VertexOutput {
    @location(0) vUv: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> skin: Skin;
var<private> position_1: vec4<f32>;
var<private> uv_1: vec2<f32>;
var<private> vUv: vec2<f32>;
var<private> gl_Position: vec4<f32>;

fn glint_at_Skin_weights(i: i32) -> f32 {
    var i_1: i32;

    i_1 = i;
    let _e13 = i_1;
    let _e16 = skin.weights[_e13];
    return _e16.x;
}

fn glint_at_Skin_uvOffsets(i_2: i32) -> vec2<f32> {
    var i_3: i32;

    i_3 = i_2;
    let _e13 = i_3;
    let _e16 = skin.uvOffsets[_e13];
    return _e16.xy;
}

fn main_1() {
    var w: f32;
    var local: vec4<f32>;
    var p: vec4<f32>;

    let _e16 = glint_at_Skin_weights(0i);
    let _e19 = glint_at_Skin_weights(2i);
    w = (_e16 + _e19);
    let _e22 = skin;
    if (_e22.enabled != 0u) {
        let _e29 = skin.bones[1];
        let _e30 = position_1;
        let _e32 = w;
        local = ((_e29 * _e30) * _e32);
    } else {
        let _e34 = position_1;
        local = _e34;
    }
    let _e36 = local;
    p = _e36;
    let _e41 = skin.uvRotation[0];
    let _e42 = _e41.xy;
    let _e46 = skin.uvRotation[1];
    let _e47 = _e46.xy;
    let _e55 = uv_1;
    let _e59 = glint_at_Skin_uvOffsets(1i);
    vUv = ((mat2x2<f32>(vec2<f32>(_e42.x, _e42.y), vec2<f32>(_e47.x, _e47.y)) * _e55) + _e59);
    let _e62 = p;
    gl_Position = _e62;
    let _e64 = gl_Position;
    let _e66 = gl_Position;
    gl_Position.z = ((_e64.z + _e66.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec4<f32>, @location(1) uv: vec2<f32>) -> VertexOutput {
    position_1 = position;
    uv_1 = uv;
    main_1();
    let _e22 = vUv;
    let _e24 = gl_Position;
    return VertexOutput(_e22, _e24);
}
