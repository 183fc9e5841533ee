struct Params {
    count: u32,
    passes: u32,
}

struct Data {
    values: array<f32>,
}

@group(0) @binding(0) 
var<uniform> global: Params;
@group(0) @binding(1) 
var<storage, read_write> global_1: Data;
var<workgroup> tile: array<f32, 64>;
var<private> gl_LocalInvocationID_1: vec3<u32>;
var<private> gl_WorkGroupID_1: vec3<u32>;

fn glint_memoryBarrierShared() {
    return;
}

fn exchange(l: u32) {
    var l_1: u32;
    var mine: f32;

    l_1 = l;
    workgroupBarrier();
    let _e9 = l_1;
    let _e11 = tile[_e9];
    mine = _e11;
    workgroupBarrier();
    let _e14 = l_1;
    let _e17 = mine;
    tile[(63u - _e14)] = _e17;
    return;
}

fn main_1() {
    var l_2: u32;
    var base: u32;
    var p: u32 = 0u;
    var i: u32;
    var local: f32;
    var v: f32 = 0f;
    var k: u32 = 0u;

    let _e7 = global.passes;
    if (_e7 == 0u) {
        return;
    }
    let _e11 = gl_LocalInvocationID_1;
    l_2 = _e11.x;
    let _e15 = gl_WorkGroupID_1;
    base = (_e15.x * 64u);
    loop {
        let _e22 = p;
        let _e23 = global.passes;
        if !((_e22 < _e23)) {
            break;
        }
        {
            let _e29 = base;
            let _e30 = l_2;
            i = (_e29 + _e30);
            let _e33 = l_2;
            let _e35 = i;
            let _e36 = global.count;
            if (_e35 < _e36) {
                let _e38 = i;
                let _e40 = global_1.values[_e38];
                local = _e40;
            } else {
                local = 0f;
            }
            let _e43 = local;
            tile[_e33] = _e43;
            let _e44 = global.passes;
            if (_e44 > 1u) {
                {
                    workgroupBarrier();
                    workgroupBarrier();
                }
            }
            let _e47 = l_2;
            exchange(_e47);
            workgroupBarrier();
            let _e48 = i;
            let _e49 = global.count;
            if (_e48 < _e49) {
                let _e51 = i;
                let _e53 = l_2;
                let _e55 = tile[_e53];
                global_1.values[_e51] = _e55;
            }
        }
        continuing {
            let _e26 = p;
            p = (_e26 + 1u);
        }
    }
    let _e58 = l_2;
    switch (i32(_e58) & 1i) {
        case 0: {
            {
                v = 1f;
                break;
            }
        }
        default: {
            {
                v = 2f;
                break;
            }
        }
    }
    let _e64 = l_2;
    let _e66 = v;
    tile[_e64] = _e66;
    workgroupBarrier();
    loop {
        let _e69 = k;
        if !((_e69 < u32(i32(arrayLength((&global_1.values)))))) {
            break;
        }
        {
            workgroupBarrier();
        }
        continuing {
            let _e75 = k;
            k = (_e75 + 64u);
        }
    }
    return;
}

@compute @workgroup_size(64, 1, 1) 
fn main(@builtin(local_invocation_id) gl_LocalInvocationID: vec3<u32>, @builtin(workgroup_id) gl_WorkGroupID: vec3<u32>) {
    gl_LocalInvocationID_1 = gl_LocalInvocationID;
    gl_WorkGroupID_1 = gl_WorkGroupID;
    main_1();
    return;
}
