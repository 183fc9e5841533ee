struct Counts {
    total: u32,
    values: array<u32>,
}

@group(0) @binding(0) 
var<storage, read_write> global: Counts;
var<private> gl_GlobalInvocationID_1: vec3<u32>;

fn main_1() {
    var i: u32;

    let _e5 = gl_GlobalInvocationID_1;
    i = _e5.x;
    let _e8 = i;
    let _e9 = global.total;
    if (_e8 < _e9) {
        {
            let _e11 = i;
            let _e13 = i;
            let _e15 = global.values[_e13];
            let _e18 = global.total;
            global.values[_e11] = ((_e15 * 2u) + _e18);
            return;
        }
    } else {
        return;
    }
}

@compute @workgroup_size(64, 1, 1) 
fn main(@builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>) {
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    main_1();
    return;
}
