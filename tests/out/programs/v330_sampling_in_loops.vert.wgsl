struct Uniforms {
    mvp: mat4x4<f32>,
    eye: vec3<f32>,
    heightScale: f32,
}

struct VertexOutput {
    @location(0) uv: vec2<f32>,
    @location(1) viewDir: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> aPos_1: vec3<f32>;
var<private> aUV_1: vec2<f32>;
var<private> uv: vec2<f32>;
var<private> viewDir: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e10 = aUV_1;
    uv = _e10;
    let _e11 = uniforms.eye;
    let _e12 = aPos_1;
    viewDir = normalize((_e11 - _e12));
    let _e16 = uniforms.mvp;
    let _e17 = aPos_1;
    gl_Position = (_e16 * vec4<f32>(_e17.x, _e17.y, _e17.z, 1f));
    let _e25 = gl_Position;
    let _e27 = gl_Position;
    gl_Position.z = ((_e25.z + _e27.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPos: vec3<f32>, @location(1) aUV: vec2<f32>) -> VertexOutput {
    aPos_1 = aPos;
    aUV_1 = aUV;
    main_1();
    let _e19 = uv;
    let _e21 = viewDir;
    let _e23 = gl_Position;
    return VertexOutput(_e19, _e21, _e23);
}
