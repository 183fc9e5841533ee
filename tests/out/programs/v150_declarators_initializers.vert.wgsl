struct Uniforms {
    a: f32,
    b: f32,
    c: f32,
    dir: vec3<f32>,
    count: i32,
    tint: vec4<f32>,
}

struct VertexOutput {
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e14 = p_1;
    let _e15 = uniforms.a;
    let _e16 = uniforms.b;
    let _e18 = uniforms.c;
    let _e21 = uniforms.dir;
    let _e22 = uniforms.count;
    let _e24 = (_e21 * f32(_e22));
    gl_Position = ((_e14 * ((_e15 + _e16) + _e18)) + vec4<f32>(_e24.x, _e24.y, _e24.z, 0f));
    let _e32 = gl_Position;
    let _e34 = gl_Position;
    gl_Position.z = ((_e32.z + _e34.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e17 = gl_Position;
    return VertexOutput(_e17);
}
