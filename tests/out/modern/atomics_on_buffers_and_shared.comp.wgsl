struct Values {
    values: array<u32>,
}

struct Histogram {
    total: u32,
    bins: array<u32, 16>,
}

struct Histogram_1 {
    total: atomic<u32>,
    bins: array<atomic<u32>, 16>,
}

@group(0) @binding(0) 
var<storage> global: Values;
@group(0) @binding(1) 
var<storage, read_write> histogram: Histogram_1;
var<workgroup> local_bins: array<atomic<u32>, 16>;
var<workgroup> low: atomic<i32>;
var<private> gl_GlobalInvocationID_1: vec3<u32>;
var<private> gl_LocalInvocationIndex_1: u32;

fn glint_atomicAdd(m: ptr<function, u32>, v: u32) -> u32 {
    var v_1: u32;
    var o: u32;

    v_1 = v;
    let _e3 = (*m);
    o = _e3;
    let _e5 = o;
    let _e6 = v_1;
    (*m) = (_e5 + _e6);
    let _e8 = o;
    return _e8;
}

fn glint_atomicAdd_1(m_1: ptr<function, i32>, v_2: i32) -> i32 {
    var v_3: i32;
    var o_1: i32;

    v_3 = v_2;
    let _e3 = (*m_1);
    o_1 = _e3;
    let _e5 = o_1;
    let _e6 = v_3;
    (*m_1) = (_e5 + _e6);
    let _e8 = o_1;
    return _e8;
}

fn glint_atomicMax(m_2: ptr<function, u32>, v_4: u32) -> u32 {
    var v_5: u32;
    var o_2: u32;

    v_5 = v_4;
    let _e3 = (*m_2);
    o_2 = _e3;
    let _e5 = o_2;
    let _e6 = v_5;
    (*m_2) = max(_e5, _e6);
    let _e8 = o_2;
    return _e8;
}

fn glint_atomicMax_1(m_3: ptr<function, i32>, v_6: i32) -> i32 {
    var v_7: i32;
    var o_3: i32;

    v_7 = v_6;
    let _e3 = (*m_3);
    o_3 = _e3;
    let _e5 = o_3;
    let _e6 = v_7;
    (*m_3) = max(_e5, _e6);
    let _e8 = o_3;
    return _e8;
}

fn glint_atomicMin(m_4: ptr<function, u32>, v_8: u32) -> u32 {
    var v_9: u32;
    var o_4: u32;

    v_9 = v_8;
    let _e3 = (*m_4);
    o_4 = _e3;
    let _e5 = o_4;
    let _e6 = v_9;
    (*m_4) = min(_e5, _e6);
    let _e8 = o_4;
    return _e8;
}

fn glint_atomicMin_1(m_5: ptr<function, i32>, v_10: i32) -> i32 {
    var v_11: i32;
    var o_5: i32;

    v_11 = v_10;
    let _e3 = (*m_5);
    o_5 = _e3;
    let _e5 = o_5;
    let _e6 = v_11;
    (*m_5) = min(_e5, _e6);
    let _e8 = o_5;
    return _e8;
}

fn glint_atomicOr(m_6: ptr<function, u32>, v_12: u32) -> u32 {
    var v_13: u32;
    var o_6: u32;

    v_13 = v_12;
    let _e3 = (*m_6);
    o_6 = _e3;
    let _e5 = o_6;
    let _e6 = v_13;
    (*m_6) = (_e5 | _e6);
    let _e8 = o_6;
    return _e8;
}

fn glint_atomicOr_1(m_7: ptr<function, i32>, v_14: i32) -> i32 {
    var v_15: i32;
    var o_7: i32;

    v_15 = v_14;
    let _e3 = (*m_7);
    o_7 = _e3;
    let _e5 = o_7;
    let _e6 = v_15;
    (*m_7) = (_e5 | _e6);
    let _e8 = o_7;
    return _e8;
}

fn main_1() {
    var i: u32;
    var v_16: u32;
    var local: u32;
    var local_1: u32;
    var before: u32;
    var local_2: i32;
    var local_3: u32;
    var local_4: u32;

    let _e6 = gl_GlobalInvocationID_1;
    i = _e6.x;
    let _e10 = gl_LocalInvocationIndex_1;
    if (_e10 < 16u) {
        {
            let _e13 = gl_LocalInvocationIndex_1;
            atomicStore((&local_bins[_e13]), 0u);
        }
    }
    workgroupBarrier();
    let _e16 = i;
    let _e18 = global.values[_e16];
    v_16 = _e18;
    let _e21 = v_16;
    let _e25 = atomicAdd((&local_bins[(_e21 % 16u)]), 1u);
    let _e26 = v_16;
    let _e28 = atomicMax((&histogram.total), _e26);
    before = _e28;
    let _e30 = v_16;
    let _e32 = atomicMin((&low), i32(_e30));
    workgroupBarrier();
    let _e33 = gl_LocalInvocationIndex_1;
    if (_e33 < 16u) {
        {
            let _e36 = gl_LocalInvocationIndex_1;
            let _e38 = atomicLoad((&local_bins[_e36]));
            let _e39 = gl_LocalInvocationIndex_1;
            let _e42 = atomicAdd((&histogram.bins[_e39]), _e38);
        }
    }
    let _e43 = before;
    let _e49 = atomicOr((&histogram.bins[0i]), (_e43 & 1u));
    return;
}

@compute @workgroup_size(64, 1, 1) 
fn main(@builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>, @builtin(local_invocation_index) gl_LocalInvocationIndex: u32) {
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    gl_LocalInvocationIndex_1 = gl_LocalInvocationIndex;
    main_1();
    return;
}
