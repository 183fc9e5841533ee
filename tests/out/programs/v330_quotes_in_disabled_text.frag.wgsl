struct FragmentOutput {
    @location(0) c: vec4<f32>,
}

var<private> c: vec4<f32>;

fn main_1() {
    c = vec4(1f);
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e3 = c;
    return FragmentOutput(_e3);
}
