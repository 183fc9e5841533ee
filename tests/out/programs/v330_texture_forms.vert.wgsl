struct Uniforms {
    uModel: mat4x4<f32>,
    uViewProjection: mat4x4<f32>,
    uLayer: f32,
}

struct VertexOutput {
    @location(0) vWorld: vec3<f32>,
    @location(1) vNormal: vec3<f32>,
    @location(2) vUv: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> aPos_1: vec3<f32>;
var<private> aNormal_1: vec3<f32>;
var<private> aUv_1: vec2<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> vWorld: vec3<f32>;
var<private> vNormal: vec3<f32>;
var<private> vUv: vec2<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var world: vec4<f32>;

    let _e12 = uniforms.uModel;
    let _e13 = aPos_1;
    world = (_e12 * vec4<f32>(_e13.x, _e13.y, _e13.z, 1f));
    let _e21 = world;
    vWorld = _e21.xyz;
    let _e23 = uniforms.uModel;
    let _e33 = aNormal_1;
    vNormal = (mat3x3<f32>(_e23[0].xyz, _e23[1].xyz, _e23[2].xyz) * _e33);
    let _e35 = aUv_1;
    vUv = _e35;
    let _e37 = uniforms.uViewProjection;
    let _e38 = world;
    gl_Position = (_e37 * _e38);
    let _e41 = gl_Position;
    let _e43 = gl_Position;
    gl_Position.z = ((_e41.z + _e43.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPos: vec3<f32>, @location(1) aNormal: vec3<f32>, @location(2) aUv: vec2<f32>) -> VertexOutput {
    aPos_1 = aPos;
    aNormal_1 = aNormal;
    aUv_1 = aUv;
    main_1();
    let _e25 = vWorld;
    let _e27 = vNormal;
    let _e29 = vUv;
    let _e31 = gl_Position;
    return VertexOutput(_e25, _e27, _e29, _e31);
}
