struct Palette {
    colors: array<vec4<f32>>,
}

@group(0) @binding(0) 
var result: texture_storage_2d<rgba8unorm,write>;
@group(0) @binding(1) 
var heights: texture_storage_2d<r32float,read>;
@group(0) @binding(2) 
var<storage> palette: Palette;
var<workgroup> tile: array<f32, 64>;
var<private> gl_GlobalInvocationID_1: vec3<u32>;
var<private> gl_LocalInvocationIndex_1: u32;

fn main_1() {
    var p: vec2<i32>;
    var h: f32;
    var size: vec2<i32>;

    let _e7 = gl_GlobalInvocationID_1;
    p = vec2<i32>(_e7.xy);
    let _e12 = gl_LocalInvocationIndex_1;
    let _e14 = p;
    let _e15 = textureLoad(heights, _e14);
    tile[_e12] = _e15.x;
    workgroupBarrier();
    let _e18 = gl_LocalInvocationIndex_1;
    let _e21 = tile[(63u - _e18)];
    h = _e21;
    let _e23 = textureDimensions(result);
    size = vec2<i32>(_e23);
    let _e26 = p;
    let _e28 = size;
    let _e31 = p;
    let _e33 = size;
    if ((_e26.x < _e28.x) && (_e31.y < _e33.y)) {
        {
            let _e37 = p;
            let _e38 = h;
            let _e44 = palette.colors[u32((_e38 * 15f))];
            textureStore(result, _e37, _e44);
            return;
        }
    } else {
        return;
    }
}

@compute @workgroup_size(8, 8, 1) 
fn main(@builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>, @builtin(local_invocation_index) gl_LocalInvocationIndex: u32) {
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    gl_LocalInvocationIndex_1 = gl_LocalInvocationIndex;
    main_1();
    return;
}
