struct Push {
    glint_offset_pad0_: f32,
    glint_offset_pad1_: f32,
    glint_offset_pad2_: f32,
    glint_offset_pad3_: f32,
    glint_offset_pad4_: f32,
    glint_offset_pad5_: f32,
    glint_offset_pad6_: f32,
    glint_offset_pad7_: f32,
    glint_offset_pad8_: f32,
    glint_offset_pad9_: f32,
    glint_offset_pad10_: f32,
    glint_offset_pad11_: f32,
    glint_offset_pad12_: f32,
    glint_offset_pad13_: f32,
    glint_offset_pad14_: f32,
    glint_offset_pad15_: f32,
    color: vec4<f32>,
    glint_offset_pad16_: f32,
    glint_offset_pad17_: f32,
    glint_offset_pad18_: f32,
    glint_offset_pad19_: f32,
    scale: f32,
    bias: f32,
}

struct FragmentOutput {
    @location(0) outColor: vec4<f32>,
}

var<immediate> push: Push;
var<private> outColor: vec4<f32>;

fn main_1() {
    let _e48 = push;
    let _e50 = push;
    let _e53 = push;
    outColor = ((_e48.color * _e50.scale) + vec4(_e53.bias));
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e50 = outColor;
    return FragmentOutput(_e50);
}
