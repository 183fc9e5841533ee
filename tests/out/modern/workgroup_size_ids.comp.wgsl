struct Data {
    values: array<u32>,
}

@id(3) override GROUP: i32 = 64i;

@group(0) @binding(0) 
var<storage, read_write> global: Data;
var<private> gl_GlobalInvocationID_1: vec3<u32>;

fn main_1() {
    let _e4 = gl_GlobalInvocationID_1;
    global.values[_e4.x] = (u32(GROUP) + vec3<u32>(u32(GROUP), 2u, 1u).x);
    return;
}

@compute @workgroup_size(u32(GROUP), 2, 1) 
fn main(@builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>) {
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    main_1();
    return;
}
