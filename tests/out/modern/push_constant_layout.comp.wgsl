struct Result {
    total: u32,
}

struct Push {
    direction: vec3<f32>,
    scale: f32,
    offset: vec2<f32>,
    count: u32,
}

@group(0) @binding(0) 
var<storage, read_write> result: Result;
var<immediate> push: Push;

fn main_1() {
    let _e13 = push;
    let _e16 = push;
    let _e19 = push;
    let _e24 = push;
    result.total = (u32(((_e13.direction.x * _e16.scale) + _e19.offset.y)) + _e24.count);
    return;
}

@compute @workgroup_size(1, 1, 1) 
fn main() {
    main_1();
    return;
}
