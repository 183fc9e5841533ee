struct Uniforms {
    highlighted: u32,
    mask: vec2<u32>,
    threshold: f32,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> height_1: f32;
var<private> color: vec4<f32>;

fn weight(h: f32) -> f32 {
    var h_1: f32;

    h_1 = h;
    let _e10 = h_1;
    let _e13 = h_1;
    let _e16 = h_1;
    return ((_e10 * 0.5f) + ((_e13 + 1f) * _e16));
}

fn main_1() {
    var above: bool;
    var tint: vec3<f32>;
    var steps: vec2<i32>;
    var lit: vec4<f32>;
    var masked: vec2<f32>;
    var d: f32;

    let _e8 = height_1;
    let _e9 = uniforms.threshold;
    above = (_e8 > _e9);
    let _e12 = uniforms.highlighted;
    let _e21 = above;
    tint = ((vec3(select(0f, 1f, (_e12 != 0u))) * 0.5f) + (vec3(select(0f, 1f, _e21)) * 0.25f));
    let _e30 = height_1;
    let _e33 = uniforms.highlighted;
    steps = vec2(select(0i, 1i, ((_e30 < 0f) || (_e33 != 0u))));
    let _e42 = height_1;
    let _e43 = uniforms.threshold;
    lit = vec4(select(0f, 1f, !((_e42 < _e43))));
    let _e51 = uniforms.mask;
    masked = select(vec2(0f), vec2(1f), (_e51 != vec2(0u)));
    let _e61 = height_1;
    let _e62 = height_1;
    let _e64 = uniforms.threshold;
    d = ((_e61 * _e62) + (_e64 * 2f));
    let _e69 = tint;
    let _e75 = lit;
    let _e77 = masked;
    let _e78 = steps;
    let _e81 = d;
    let _e82 = height_1;
    let _e83 = weight(_e82);
    color = ((vec4<f32>(_e69.x, _e69.y, _e69.z, 1f) * _e75) + vec4<f32>(_e77.x, _e77.y, f32(_e78.x), (_e81 * _e83)));
    return;
}

@fragment 
fn main(@location(0) height: f32) -> FragmentOutput {
    height_1 = height;
    main_1();
    let _e13 = color;
    return FragmentOutput(_e13);
}
