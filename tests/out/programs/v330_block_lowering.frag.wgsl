struct Material {
    baseColor: vec4<f32>,
    roughness: array<vec4<f32>, 2>,
    flags: vec2<u32>,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(0) @binding(1) 
var<uniform> global: Material;
var<private> vUv_1: vec2<f32>;
var<private> color: vec4<f32>;

fn glint_at_Material_roughness(i: i32) -> f32 {
    var i_1: i32;

    i_1 = i;
    let _e8 = i_1;
    let _e10 = global.roughness[_e8];
    return _e10.x;
}

fn main_1() {
    let _e8 = global.baseColor;
    let _e11 = glint_at_Material_roughness(1i);
    color = (_e8 * _e11);
    let _e13 = global.flags;
    if (_e13 != vec2(0u)).y {
        let _e18 = color;
        let _e20 = color;
        let _e22 = vUv_1;
        let _e23 = (_e20.xy + _e22);
        color.x = _e23.x;
        color.y = _e23.y;
        return;
    } else {
        return;
    }
}

@fragment 
fn main(@location(0) vUv: vec2<f32>) -> FragmentOutput {
    vUv_1 = vUv;
    main_1();
    let _e13 = color;
    return FragmentOutput(_e13);
}
