struct VertexOutput {
    @location(0) glint_sample: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
var<private> glint_sample: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e2 = p_1;
    glint_sample = _e2;
    let _e4 = p_1;
    gl_Position = _e4;
    let _e6 = gl_Position;
    let _e8 = gl_Position;
    gl_Position.z = ((_e6.z + _e8.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e7 = glint_sample;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
