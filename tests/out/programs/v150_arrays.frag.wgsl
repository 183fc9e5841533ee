struct Uniforms {
    weights: array<vec4<f32>, 4>,
    offsets: array<vec4<f32>, 3>,
    dirs: array<vec3<f32>, 2>,
    colors: array<vec4<f32>, 2>,
    ids: array<vec4<i32>, 3>,
    rots: array<vec4<f32>, 4>,
    flags: array<vec4<u32>, 2>,
}

struct FragmentOutput {
    @location(0) o: vec4<f32>,
}

var<private> o: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn glint_at_weights(i: i32) -> f32 {
    var i_1: i32;

    i_1 = i;
    let _e17 = i_1;
    let _e19 = uniforms.weights[_e17];
    return _e19.x;
}

fn glint_at_offsets(i_2: i32) -> vec2<f32> {
    var i_3: i32;

    i_3 = i_2;
    let _e17 = i_3;
    let _e19 = uniforms.offsets[_e17];
    return _e19.xy;
}

fn glint_at_ids(i_4: i32) -> i32 {
    var i_5: i32;

    i_5 = i_4;
    let _e17 = i_5;
    let _e19 = uniforms.ids[_e17];
    return _e19.x;
}

fn glint_at_rots(i_6: i32) -> mat2x2<f32> {
    var i_7: i32;

    i_7 = i_6;
    let _e18 = i_7;
    let _e23 = uniforms.rots[((2i * _e18) + 0i)];
    let _e24 = _e23.xy;
    let _e26 = i_7;
    let _e31 = uniforms.rots[((2i * _e26) + 1i)];
    let _e32 = _e31.xy;
    return mat2x2<f32>(vec2<f32>(_e24.x, _e24.y), vec2<f32>(_e32.x, _e32.y));
}

fn glint_at_flags(i_8: i32) -> bool {
    var i_9: i32;

    i_9 = i_8;
    let _e17 = i_9;
    let _e19 = uniforms.flags[_e17];
    return (_e19.x != 0u);
}

fn main_1() {
    var all_: array<f32, 4>;

    let _e17 = uniforms.weights[0];
    let _e21 = uniforms.weights[1];
    let _e25 = uniforms.weights[2];
    let _e29 = uniforms.weights[3];
    all_ = array<f32, 4>(_e17.x, _e21.x, _e25.x, _e29.x);
    let _e35 = all_[0];
    let _e38 = all_[1];
    let _e41 = glint_at_weights(2i);
    let _e44 = glint_at_weights(3i);
    o = vec4<f32>(_e35, _e38, _e41, _e44);
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e17 = o;
    return FragmentOutput(_e17);
}
