struct VertexOutput {
    @location(0) uv: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec2<f32>;
var<private> uv: vec2<f32>;
@group(0) @binding(0) 
var displacement: texture_2d<f32>;
@group(0) @binding(1) 
var displacement_sampler: sampler;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e4 = p_1;
    uv = _e4;
    let _e6 = p_1;
    let _e7 = p_1;
    let _e9 = textureSampleLevel(displacement, displacement_sampler, _e7, 0f);
    let _e11 = (_e6 + _e9.xy);
    gl_Position = vec4<f32>(_e11.x, _e11.y, 0f, 1f);
    let _e18 = gl_Position;
    let _e20 = gl_Position;
    gl_Position.z = ((_e18.z + _e20.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec2<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e11 = uv;
    let _e13 = gl_Position;
    return VertexOutput(_e11, _e13);
}
