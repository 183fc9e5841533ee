struct Uniforms {
    mvp: mat4x4<f32>,
    height: f32,
    lightColor: vec3<f32>,
}

struct VertexOutput {
    @location(0) v_uv: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec3<f32>;
var<private> texcoord_1: vec2<f32>;
var<private> v_uv: vec2<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var h: f32;

    let _e9 = uniforms.height;
    let _e10 = texcoord_1;
    h = (_e9 * _e10.x);
    let _e14 = texcoord_1;
    v_uv = _e14;
    let _e16 = uniforms.mvp;
    let _e17 = position_1;
    let _e19 = h;
    let _e22 = (_e17 + vec3<f32>(0f, _e19, 0f));
    gl_Position = (_e16 * vec4<f32>(_e22.x, _e22.y, _e22.z, 1f));
    let _e30 = gl_Position;
    let _e32 = gl_Position;
    gl_Position.z = ((_e30.z + _e32.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>, @location(1) texcoord: vec2<f32>) -> VertexOutput {
    position_1 = position;
    texcoord_1 = texcoord;
    main_1();
    let _e17 = v_uv;
    let _e19 = gl_Position;
    return VertexOutput(_e17, _e19);
}
