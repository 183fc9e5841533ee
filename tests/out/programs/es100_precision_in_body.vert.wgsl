struct Uniforms {
    scale: f32,
    invert: u32,
}

struct VertexOutput {
    @location(0) col: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> pos_1: vec3<f32>;
var<private> col: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var p: vec4<f32>;

    let _e6 = pos_1;
    let _e7 = uniforms.scale;
    let _e8 = (_e6 * _e7);
    p = vec4<f32>(_e8.x, _e8.y, _e8.z, 1f);
    let _e15 = pos_1;
    col = vec4<f32>(_e15.x, _e15.y, _e15.z, 1f);
    let _e22 = p;
    gl_Position = _e22;
    let _e24 = gl_Position;
    let _e26 = gl_Position;
    gl_Position.z = ((_e24.z + _e26.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) pos: vec3<f32>) -> VertexOutput {
    pos_1 = pos;
    main_1();
    let _e11 = col;
    let _e13 = gl_Position;
    return VertexOutput(_e11, _e13);
}
