struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> fog_1: f32;

fn main_1() {
    let _e9 = fog_1;
    fragColor = mix(vec4<f32>(0.5f, 0.6f, 0.7f, 1f), vec4(1f), vec4(_e9));
    return;
}

@fragment 
fn main(@location(0) fog: f32) -> FragmentOutput {
    fog_1 = fog;
    main_1();
    let _e7 = fragColor;
    return FragmentOutput(_e7);
}
