struct VertexOutput {
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec2<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e2 = p_1;
    gl_Position = vec4<f32>(_e2.x, _e2.y, 0f, 1f);
    let _e9 = gl_Position;
    let _e11 = gl_Position;
    gl_Position.z = ((_e9.z + _e11.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec2<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e5 = gl_Position;
    return VertexOutput(_e5);
}
