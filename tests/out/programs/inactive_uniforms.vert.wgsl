struct Uniforms {
    used: vec4<f32>,
    unusedVert: vec4<f32>,
    unusedScale: f32,
    unusedFrag: vec3<f32>,
}

struct VertexOutput {
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e10 = p_1;
    let _e11 = uniforms.used;
    gl_Position = (_e10 + _e11);
    let _e14 = gl_Position;
    let _e16 = gl_Position;
    gl_Position.z = ((_e14.z + _e16.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e13 = gl_Position;
    return VertexOutput(_e13);
}
