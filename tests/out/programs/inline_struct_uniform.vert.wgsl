struct Fog {
    color: vec3<f32>,
    density: f32,
}

struct Uniforms {
    fog: Fog,
}

struct VertexOutput {
    @location(0) c: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> c: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var f: Fog;

    let _e4 = uniforms.fog;
    f = _e4;
    let _e6 = f;
    let _e8 = uniforms.fog;
    c = vec4<f32>(_e6.color.x, _e6.color.y, _e6.color.z, _e8.density);
    let _e15 = p_1;
    gl_Position = _e15;
    let _e17 = gl_Position;
    let _e19 = gl_Position;
    gl_Position.z = ((_e17.z + _e19.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e9 = c;
    let _e11 = gl_Position;
    return VertexOutput(_e9, _e11);
}
