struct Data {
    values: array<u32>,
}

@group(0) @binding(0) 
var<storage, read_write> global: Data;
var<private> gl_GlobalInvocationID_1: vec3<u32>;

fn corners(config: u32) -> u32 {
    var config_1: u32;
    var glint_undefined: u32;

    config_1 = config;
    let _e4 = config_1;
    switch _e4 {
        case 1u: {
            return 3u;
        }
        case 2u, 3u: {
            let _e6 = config_1;
            if (_e6 == 2u) {
                {
                    return 4u;
                }
            } else {
                {
                    return 5u;
                }
            }
        }
        default: {
            return 0u;
        }
    }
    {
        let _e13 = glint_undefined;
        return _e13;
    }
}

fn main_1() {
    var i: u32;
    var k: u32 = 0u;

    let _e3 = gl_GlobalInvocationID_1;
    i = _e3.x;
    loop {
        let _e8 = k;
        if !((_e8 < 2u)) {
            break;
        }
        {
            let _e15 = i;
            let _e17 = global.values[_e15];
            let _e18 = k;
            switch (_e17 + _e18) {
                case 7u: {
                    continue;
                }
                default: {
                    let _e20 = i;
                    let _e22 = i;
                    let _e24 = global.values[_e22];
                    let _e25 = corners(_e24);
                    global.values[_e20] = _e25;
                }
            }
        }
        continuing {
            let _e12 = k;
            k = (_e12 + 1u);
        }
    }
    return;
}

@compute @workgroup_size(64, 1, 1) 
fn main(@builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>) {
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    main_1();
    return;
}
