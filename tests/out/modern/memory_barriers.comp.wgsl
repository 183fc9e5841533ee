struct Data {
    values: array<f32>,
}

@group(0) @binding(0) 
var<storage, read_write> global: Data;
var<workgroup> tile: array<f32, 64>;
var<private> gl_LocalInvocationIndex_1: u32;
var<private> gl_GlobalInvocationID_1: vec3<u32>;

fn glint_memoryBarrierShared() {
    return;
}

fn glint_groupMemoryBarrier() {
    return;
}

fn glint_memoryBarrierBuffer() {
    return;
}

fn glint_memoryBarrier() {
    return;
}

fn main_1() {
    var i: u32;
    var sum: f32;

    let _e4 = gl_LocalInvocationIndex_1;
    i = _e4;
    let _e7 = i;
    let _e9 = gl_GlobalInvocationID_1;
    let _e12 = global.values[_e9.x];
    tile[_e7] = _e12;
    workgroupBarrier();
    workgroupBarrier();
    let _e13 = i;
    let _e19 = tile[((_e13 + 1u) % 64u)];
    let _e20 = i;
    let _e22 = tile[_e20];
    sum = (_e19 + _e22);
    storageBarrier();
    workgroupBarrier();
    workgroupBarrier();
    let _e25 = gl_GlobalInvocationID_1;
    let _e28 = sum;
    global.values[_e25.x] = _e28;
    storageBarrier();
    storageBarrier();
    workgroupBarrier();
    return;
}

@compute @workgroup_size(64, 1, 1) 
fn main(@builtin(local_invocation_index) gl_LocalInvocationIndex: u32, @builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>) {
    gl_LocalInvocationIndex_1 = gl_LocalInvocationIndex;
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    main_1();
    return;
}
