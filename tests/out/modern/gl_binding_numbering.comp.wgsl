@group(0) @binding(2) 
var result: texture_storage_2d<rgba8unorm,write>;
@group(0) @binding(0) 
var source: texture_2d<f32>;
@group(0) @binding(1) 
var source_sampler: sampler;
var<private> gl_GlobalInvocationID_1: vec3<u32>;

fn main_1() {
    var p: vec2<i32>;

    let _e4 = gl_GlobalInvocationID_1;
    p = vec2<i32>(_e4.xy);
    let _e8 = p;
    let _e9 = p;
    let _e14 = textureDimensions(result);
    let _e19 = textureSampleLevel(source, source_sampler, ((vec2<f32>(_e9) + vec2(0.5f)) / vec2<f32>(vec2<i32>(_e14))), 0f);
    textureStore(result, _e8, _e19);
    return;
}

@compute @workgroup_size(8, 8, 1) 
fn main(@builtin(global_invocation_id) gl_GlobalInvocationID: vec3<u32>) {
    gl_GlobalInvocationID_1 = gl_GlobalInvocationID;
    main_1();
    return;
}
