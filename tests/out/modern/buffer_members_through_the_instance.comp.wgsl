struct Particles {
    dt: f32,
    count: u32,
    positions: array<vec4<f32>>,
}

@group(0) @binding(0) 
var<storage, read_write> particles: Particles;
var<private> gl_GlobalInvocationID_1: vec3<u32>;

fn main_1() {
    var i: u32;

    let _e8 = gl_GlobalInvocationID_1;
    i = _e8.x;
    let _e11 = i;
    let _e13 = particles.count;
    if (_e11 < _e13) {
        {
            let _e15 = i;
            let _e18 = particles.positions[_e15];
            let _e20 = i;
            let _e23 = particles.positions[_e20];
            let _e26 = particles.dt;
            let _e27 = i;
            let _e30 = particles.positions[_e27];
            let _e34 = (_e23.xyz + vec3((_e26 * _e30.w)));
            particles.positions[_e15].x = _e34.x;
            particles.positions[_e15].y = _e34.y;
            particles.positions[_e15].z = _e34.z;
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
