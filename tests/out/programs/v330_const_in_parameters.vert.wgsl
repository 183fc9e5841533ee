struct VertexOutput {
    @location(0) shade: f32,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec4<f32>;
var<private> shade: f32;
var<private> gl_Position: vec4<f32>;

fn halve(x: f32) -> f32 {
    return (x * 0.5f);
}

fn offset(v: vec2<f32>, by: f32) -> vec2<f32> {
    var by_1: f32;

    by_1 = by;
    let _e5 = by_1;
    return (v + vec2(_e5));
}

fn main_1() {
    let _e2 = position_1;
    let _e4 = halve(_e2.z);
    let _e5 = position_1;
    let _e8 = offset(_e5.xy, 1f);
    shade = (_e4 + _e8.x);
    let _e12 = position_1;
    gl_Position = _e12;
    let _e14 = gl_Position;
    let _e16 = gl_Position;
    gl_Position.z = ((_e14.z + _e16.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec4<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e7 = shade;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
