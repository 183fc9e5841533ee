struct Push {
    offset: f32,
    count: u32,
}

struct Values {
    values: array<f32>,
}

@id(0) override SCALE: f32 = 2f;
@id(1) override ITERATIONS: i32 = 4i;

var<immediate> push: Push;
@group(0) @binding(0) 
var<storage, read_write> global: Values;
var<private> gl_GlobalInvocationID_1: vec3<u32>;

fn main_1() {
    var i: u32;
    var v: f32;
    var k: i32 = 0i;

    let _e10 = gl_GlobalInvocationID_1;
    i = _e10.x;
    let _e13 = i;
    let _e14 = push;
    if (_e13 >= _e14.count) {
        {
            return;
        }
    }
    let _e17 = i;
    let _e19 = global.values[_e17];
    v = _e19;
    loop {
        let _e23 = k;
        if !((_e23 < ITERATIONS)) {
            break;
        }
        {
            let _e29 = v;
            let _e31 = push;
            v = ((_e29 * SCALE) + _e31.offset);
        }
        continuing {
            let _e26 = k;
            k = (_e26 + 1i);
        }
    }
    let _e34 = i;
    let _e36 = v;
    global.values[_e34] = _e36;
    return;
}

@compute @workgroup_size(64, 1, 1) 
fn main(@builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>) {
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    main_1();
    return;
}
