struct Uniforms {
    f: f32,
    i: i32,
    u: u32,
    b: u32,
    v2_: vec2<f32>,
    v3_: vec3<f32>,
    v4_: vec4<f32>,
    iv2_: vec2<i32>,
    iv3_: vec3<i32>,
    uv4_: vec4<u32>,
    bv2_: vec2<u32>,
    bv3_: vec3<u32>,
    extra: f32,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> color: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    var local: vec4<f32>;

    let _e27 = uniforms.b;
    if (_e27 != 0u) {
        let _e30 = uniforms.v3_;
        let _e31 = uniforms.extra;
        local = vec4<f32>(_e30.x, _e30.y, _e30.z, _e31);
    } else {
        local = vec4(0f);
    }
    let _e39 = local;
    color = _e39;
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e29 = color;
    return FragmentOutput(_e29);
}
