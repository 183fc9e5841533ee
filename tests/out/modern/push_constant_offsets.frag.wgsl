struct Push {
    glint_offset_pad0_: vec4<f32>,
    glint_offset_pad1_: vec4<f32>,
    glint_offset_pad2_: vec4<f32>,
    glint_offset_pad3_: vec4<f32>,
    color: vec4<f32>,
    glint_offset_pad4_: vec4<f32>,
    scale: f32,
    bias: f32,
}

struct FragmentOutput {
    @location(0) outColor: vec4<f32>,
}

var<immediate> push: Push;
var<private> outColor: vec4<f32>;

fn main_1() {
    let _e18 = push;
    let _e20 = push;
    let _e23 = push;
    outColor = ((_e18.color * _e20.scale) + vec4(_e23.bias));
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e20 = outColor;
    return FragmentOutput(_e20);
}
