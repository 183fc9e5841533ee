struct FragmentOutput {
    @location(0) outColor: vec4<f32>,
}

var<private> Shading_tint_1: vec3<f32>;
var<private> Shading_depth_1: f32;
var<private> Ids_instance_1: i32;
var<private> outColor: vec4<f32>;

fn main_1() {
    var c: vec3<f32>;
    var depth: f32 = 0.5f;

    let _e4 = Shading_tint_1;
    c = _e4;
    {
        let _e8 = c;
        let _e9 = depth;
        c = (_e8 * _e9);
    }
    let _e11 = c;
    let _e12 = Shading_depth_1;
    let _e13 = (_e11 * _e12);
    let _e14 = Ids_instance_1;
    outColor = vec4<f32>(_e13.x, _e13.y, _e13.z, f32(_e14));
    return;
}

@fragment 
fn main(@location(0) @interpolate(linear) Shading_tint: vec3<f32>, @location(1) Shading_depth: f32, @location(2) @interpolate(flat) Ids_instance: i32) -> FragmentOutput {
    Shading_tint_1 = Shading_tint;
    Shading_depth_1 = Shading_depth;
    Ids_instance_1 = Ids_instance;
    main_1();
    let _e15 = outColor;
    return FragmentOutput(_e15);
}
