struct Material {
    tint: vec3<f32>,
    shininess: f32,
}

struct Detail {
    scale: f32,
    strength: f32,
    offset: vec2<f32>,
}

struct glint_std140_Detail {
    scale: f32,
    strength: f32,
    offset: vec2<f32>,
}

struct Uniforms {
    uModel: mat4x4<f32>,
    uViewProjection: mat4x4<f32>,
    material: Material,
    detailA: glint_std140_Detail,
    detailB: glint_std140_Detail,
    uViewPos: vec3<f32>,
    uLightPos: vec3<f32>,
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

fn glint_load_Detail(v: glint_std140_Detail) -> Detail {
    var v_1: glint_std140_Detail;
    var r: Detail;

    v_1 = v;
    let _e7 = v_1;
    r.scale = _e7.scale;
    let _e10 = v_1;
    r.strength = _e10.strength;
    let _e13 = v_1;
    r.offset = _e13.offset;
    let _e15 = r;
    return _e15;
}

fn main_1() {
    var world: vec4<f32>;

    let _e20 = uniforms.uModel;
    let _e21 = aPos_1;
    world = (_e20 * vec4<f32>(_e21.x, _e21.y, _e21.z, 1f));
    let _e29 = world;
    vWorld = _e29.xyz;
    let _e31 = uniforms.uModel;
    let _e41 = aNormal_1;
    vNormal = (mat3x3<f32>(_e31[0].xyz, _e31[1].xyz, _e31[2].xyz) * _e41);
    let _e43 = aUv_1;
    vUv = _e43;
    let _e45 = uniforms.uViewProjection;
    let _e46 = world;
    gl_Position = (_e45 * _e46);
    let _e49 = gl_Position;
    let _e51 = gl_Position;
    gl_Position.z = ((_e49.z + _e51.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPos: vec3<f32>, @location(1) aNormal: vec3<f32>, @location(2) aUv: vec2<f32>) -> VertexOutput {
    aPos_1 = aPos;
    aNormal_1 = aNormal;
    aUv_1 = aUv;
    main_1();
    let _e33 = vWorld;
    let _e35 = vNormal;
    let _e37 = vUv;
    let _e39 = gl_Position;
    return VertexOutput(_e33, _e35, _e37, _e39);
}
