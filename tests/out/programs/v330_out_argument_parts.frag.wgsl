struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> weights_1: vec4<f32>;
var<private> color: vec4<f32>;

fn scale(c: ptr<function, f32>, k: f32) {
    var k_1: f32;

    k_1 = k;
    let _e5 = (*c);
    let _e6 = k_1;
    (*c) = (_e5 * _e6);
    return;
}

fn column(c_1: ptr<function, vec3<f32>>) {
    (*c_1) = vec3<f32>(1f, 0.5f, 0.25f);
    return;
}

fn main_1() {
    var m: mat3x3<f32> = mat3x3<f32>(vec3<f32>(0f, 0f, 0f), vec3<f32>(0f, 0f, 0f), vec3<f32>(0f, 0f, 0f));
    var local: f32;
    var local_1: vec3<f32>;

    let _e38 = m[1i];
    local_1 = _e38;
    column((&local_1));
    let _e39 = local_1;
    m[1i] = _e39;
    let _e15 = weights_1;
    color = _e15;
    let _e16 = color;
    let _e20 = color.w;
    local = _e20;
    scale((&local), 0.5f);
    let _e22 = local;
    color.w = _e22;
    let _e23 = color;
    let _e25 = color;
    let _e29 = m[1];
    let _e30 = (_e25.xyz + _e29);
    color.x = _e30.x;
    color.y = _e30.y;
    color.z = _e30.z;
    return;
}

@fragment 
fn main(@location(0) weights: vec4<f32>) -> FragmentOutput {
    weights_1 = weights;
    main_1();
    let _e7 = color;
    return FragmentOutput(_e7);
}
