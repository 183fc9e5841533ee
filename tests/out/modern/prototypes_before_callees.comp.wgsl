struct Values {
    values: array<f32>,
}

@group(0) @binding(0) 
var<storage, read_write> global: Values;
var<private> gl_GlobalInvocationID_1: vec3<u32>;

fn twice(x: f32) -> f32 {
    var x_1: f32;

    x_1 = x;
    let _e5 = x_1;
    return (_e5 * 2f);
}

fn split(x_2: f32, lo: ptr<function, f32>, hi: ptr<function, f32>) {
    var x_3: f32;

    x_3 = x_2;
    let _e7 = x_3;
    (*lo) = floor(_e7);
    let _e9 = x_3;
    (*hi) = fract(_e9);
    return;
}

fn shaped(x_4: f32) -> f32 {
    var x_5: f32;
    var lo_1: f32;
    var hi_1: f32;

    x_5 = x_4;
    let _e7 = x_5;
    let _e8 = twice(_e7);
    split(_e8, (&lo_1), (&hi_1));
    let _e13 = lo_1;
    let _e14 = hi_1;
    return (_e13 + (_e14 * 0.5f));
}

fn main_1() {
    var i: u32;

    let _e3 = gl_GlobalInvocationID_1;
    i = _e3.x;
    let _e6 = i;
    let _e8 = i;
    let _e10 = global.values[_e8];
    let _e11 = shaped(_e10);
    global.values[_e6] = _e11;
    return;
}

@compute @workgroup_size(64, 1, 1) 
fn main(@builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>) {
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    main_1();
    return;
}
