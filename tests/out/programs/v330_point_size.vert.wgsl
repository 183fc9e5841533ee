struct Uniforms {
    size: f32,
}

struct VertexOutput {
    @location(0) c: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> glint_PointSize: f32 = 1f;
var<private> p_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> c: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e5 = uniforms.size;
    glint_PointSize = (_e5 * 2f);
    let _e8 = glint_PointSize;
    c = vec4((_e8 / 64f));
    let _e13 = p_1;
    gl_Position = _e13;
    let _e15 = gl_Position;
    let _e17 = gl_Position;
    gl_Position.z = ((_e15.z + _e17.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e12 = c;
    let _e14 = gl_Position;
    return VertexOutput(_e12, _e14);
}
