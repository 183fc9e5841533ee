struct VertexOutput {
    @location(0) vUv: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> aPos_1: vec2<f32>;
var<private> vUv: vec2<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e2 = aPos_1;
    vUv = ((_e2 * 0.5f) + vec2(0.5f));
    let _e9 = aPos_1;
    gl_Position = vec4<f32>(_e9.x, _e9.y, 0f, 1f);
    let _e16 = gl_Position;
    let _e18 = gl_Position;
    gl_Position.z = ((_e16.z + _e18.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPos: vec2<f32>) -> VertexOutput {
    aPos_1 = aPos;
    main_1();
    let _e7 = vUv;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
