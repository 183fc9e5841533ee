struct Input {
    points: array<vec4<f32>>,
}

struct Output {
    counts: array<u32, 4>,
    sums: array<vec4<f32>>,
}

@id(0) override TILE: i32 = 64i;
@id(1) override LEVELS: i32 = 4i;

@group(0) @binding(0) 
var<storage> global: Input;
@group(0) @binding(1) 
var<storage, read_write> global_1: Output;
var<workgroup> tile: array<vec4<f32>, 64>;
var<private> gl_LocalInvocationID_1: vec3<u32>;
var<private> gl_GlobalInvocationID_1: vec3<u32>;
var<private> gl_WorkGroupID_1: vec3<u32>;

fn main_1() {
    var i: u32;
    var sum: vec4<f32> = vec4(0f);
    var k: i32 = 0i;

    let _e10 = gl_LocalInvocationID_1;
    i = _e10.x;
    let _e14 = i;
    let _e16 = gl_GlobalInvocationID_1;
    let _e19 = global.points[_e16.x];
    tile[_e14] = _e19;
    workgroupBarrier();
    loop {
        let _e25 = k;
        if !((_e25 < TILE)) {
            break;
        }
        {
            let _e31 = sum;
            let _e32 = k;
            let _e34 = tile[_e32];
            sum = (_e31 + _e34);
        }
        continuing {
            let _e28 = k;
            k = (_e28 + 1i);
        }
    }
    let _e37 = gl_WorkGroupID_1;
    let _e40 = sum;
    global_1.sums[_e37.x] = _e40;
    let _e41 = i;
    let _e47 = i;
    global_1.counts[min(_e41, u32((LEVELS - 1i)))] = _e47;
    return;
}

@compute @workgroup_size(64, 1, 1) 
fn main(@builtin(local_invocation_id) gl_LocalInvocationID: vec3<u32>, @builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>, @builtin(workgroup_id) gl_WorkGroupID: vec3<u32>) {
    gl_LocalInvocationID_1 = gl_LocalInvocationID;
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    gl_WorkGroupID_1 = gl_WorkGroupID;
    main_1();
    return;
}
