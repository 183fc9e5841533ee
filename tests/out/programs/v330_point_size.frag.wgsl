struct FragmentOutput {
    @location(0) o: vec4<f32>,
}

var<private> c_1: vec4<f32>;
var<private> o: vec4<f32>;

fn main_1() {
    let _e2 = c_1;
    o = (_e2 * vec4<f32>(0.5f, 0.5f, 0f, 1f));
    return;
}

@fragment 
fn main(@location(0) c: vec4<f32>) -> FragmentOutput {
    c_1 = c;
    main_1();
    let _e7 = o;
    return FragmentOutput(_e7);
}
