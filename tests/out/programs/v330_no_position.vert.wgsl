struct VertexOutput {
    @location(0) c: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
var<private> c: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    gl_Position = vec4(0f);
    let _e5 = p_1;
    c = _e5;
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e7 = c;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
