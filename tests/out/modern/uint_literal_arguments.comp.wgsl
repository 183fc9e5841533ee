struct Counts {
    count: u32,
    scale: f32,
    results: array<u32>,
}

@group(0) @binding(0) 
var<storage, read_write> global: Counts;
var<private> gl_LocalInvocationIndex_1: u32;
var<private> gl_GlobalInvocationID_1: vec3<u32>;

fn main_1() {
    var stride: u32;
    var limit: u32;
    var lane: u32;

    let _e7 = global.scale;
    stride = max(1u, u32(round(_e7)));
    let _e12 = global.count;
    limit = min(_e12, 256u);
    let _e17 = gl_LocalInvocationIndex_1;
    lane = clamp(_e17, 0u, 31u);
    let _e23 = gl_GlobalInvocationID_1;
    let _e26 = stride;
    let _e27 = limit;
    let _e29 = lane;
    let _e33 = stride;
    global.results[_e23.x] = (((_e26 + _e27) + max(_e29, 2u)) + clamp(_e33, 1u, 8u));
    return;
}

@compute @workgroup_size(64, 1, 1) 
fn main(@builtin(local_invocation_index) gl_LocalInvocationIndex: u32, @builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>) {
    gl_LocalInvocationIndex_1 = gl_LocalInvocationIndex;
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    main_1();
    return;
}
