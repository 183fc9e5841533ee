struct Uniforms {
    a: f32,
    b: vec3<f32>,
    m: mat4x4<f32>,
    onlyFrag: vec2<f32>,
    onlyFrag2_: vec4<f32>,
}

struct VertexOutput {
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e12 = uniforms.m;
    let _e13 = p_1;
    let _e15 = uniforms.a;
    let _e17 = uniforms.b;
    gl_Position = (((_e12 * _e13) * _e15) + vec4<f32>(_e17.x, _e17.y, _e17.z, 0f));
    let _e25 = gl_Position;
    let _e27 = gl_Position;
    gl_Position.z = ((_e25.z + _e27.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e15 = gl_Position;
    return VertexOutput(_e15);
}
