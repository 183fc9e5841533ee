struct Slots {
    owner: array<u32, 64>,
    claimed: u32,
}

struct Slots_1 {
    owner: array<atomic<u32>, 64>,
    claimed: atomic<u32>,
}

@group(0) @binding(0) 
var<storage, read_write> global: Slots_1;
var<workgroup> lock: atomic<i32>;
var<private> gl_GlobalInvocationID_1: vec3<u32>;
var<private> gl_LocalInvocationIndex_1: u32;

fn glint_atomicCompSwap(m: ptr<function, u32>, c: u32, v: u32) -> u32 {
    var c_1: u32;
    var v_1: u32;
    var o: u32;

    c_1 = c;
    v_1 = v;
    let _e5 = (*m);
    o = _e5;
    let _e7 = o;
    let _e8 = c_1;
    if (_e7 == _e8) {
        let _e10 = v_1;
        (*m) = _e10;
    }
    let _e11 = o;
    return _e11;
}

fn glint_atomicCompSwap_1(m_1: ptr<function, i32>, c_2: i32, v_2: i32) -> i32 {
    var c_3: i32;
    var v_3: i32;
    var o_1: i32;

    c_3 = c_2;
    v_3 = v_2;
    let _e5 = (*m_1);
    o_1 = _e5;
    let _e7 = o_1;
    let _e8 = c_3;
    if (_e7 == _e8) {
        let _e10 = v_3;
        (*m_1) = _e10;
    }
    let _e11 = o_1;
    return _e11;
}

fn glint_atomicAdd(m_2: ptr<function, u32>, v_4: u32) -> u32 {
    var v_5: u32;
    var o_2: u32;

    v_5 = v_4;
    let _e3 = (*m_2);
    o_2 = _e3;
    let _e5 = o_2;
    let _e6 = v_5;
    (*m_2) = (_e5 + _e6);
    let _e8 = o_2;
    return _e8;
}

fn glint_atomicAdd_1(m_3: ptr<function, i32>, v_6: i32) -> i32 {
    var v_7: i32;
    var o_3: i32;

    v_7 = v_6;
    let _e3 = (*m_3);
    o_3 = _e3;
    let _e5 = o_3;
    let _e6 = v_7;
    (*m_3) = (_e5 + _e6);
    let _e8 = o_3;
    return _e8;
}

fn main_1() {
    var id: u32;
    var slot: u32;
    var local: u32;
    var local_1: u32;
    var local_2: i32;
    var before: i32;
    var local_3: u32;

    let _e6 = gl_GlobalInvocationID_1;
    id = (_e6.x + 1u);
    let _e12 = gl_LocalInvocationIndex_1;
    if (_e12 == 0u) {
        {
            atomicStore((&lock), 0i);
        }
    }
    workgroupBarrier();
    let _e16 = id;
    slot = (_e16 % 64u);
    let _e21 = id;
    let _e22 = slot;
    loop {
        let _e48 = atomicCompareExchangeWeak((&global.owner[_e22]), 0u, _e21);
        local = _e48.old_value;
        if (_e48.exchanged || (_e48.old_value != 0u)) {
            break;
        }
    }
    let _e25 = local;
    if (_e25 == 0u) {
        {
            let _e29 = atomicAdd((&global.claimed), 1u);
        }
    }
    let _e31 = id;
    loop {
        let _e53 = atomicCompareExchangeWeak((&lock), 0i, i32(_e31));
        local_2 = _e53.old_value;
        if (_e53.exchanged || (_e53.old_value != 0i)) {
            break;
        }
    }
    let _e34 = local_2;
    before = _e34;
    let _e36 = id;
    loop {
        let _e58 = atomicCompareExchangeWeak((&global.owner[0i]), _e36, 0u);
        local_3 = _e58.old_value;
        if (_e58.exchanged || (_e58.old_value != _e36)) {
            break;
        }
    }
    let _e41 = before;
    if (_e41 != 0i) {
        {
            let _e46 = before;
            atomicStore((&global.owner[1i]), u32(_e46));
            return;
        }
    } else {
        return;
    }
}

@compute @workgroup_size(32, 1, 1) 
fn main(@builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>, @builtin(local_invocation_index) gl_LocalInvocationIndex: u32) {
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    gl_LocalInvocationIndex_1 = gl_LocalInvocationIndex;
    main_1();
    return;
}
