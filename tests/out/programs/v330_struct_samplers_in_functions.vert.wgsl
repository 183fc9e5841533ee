struct Material {
    shininess: f32,
}

struct Layer {
    scale: vec2<f32>,
}

struct glint_std140_Material {
    shininess: f32,
    glint_pad0_: f32,
    glint_pad1_: f32,
    glint_pad2_: f32,
}

struct glint_std140_Layer {
    scale: vec2<f32>,
    glint_pad0_: f32,
    glint_pad1_: f32,
}

struct Uniforms {
    uModel: mat4x4<f32>,
    uViewProjection: mat4x4<f32>,
    material: glint_std140_Material,
    layers: array<glint_std140_Layer, 2>,
    uLightPos: vec3<f32>,
    uViewPos: vec3<f32>,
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

fn glint_load_Material(v: glint_std140_Material) -> Material {
    var v_1: glint_std140_Material;
    var r: Material;

    v_1 = v;
    let _e7 = v_1;
    r.shininess = _e7.shininess;
    let _e9 = r;
    return _e9;
}

fn glint_load_Layer(v_2: glint_std140_Layer) -> Layer {
    var v_3: glint_std140_Layer;
    var r_1: Layer;

    v_3 = v_2;
    let _e7 = v_3;
    r_1.scale = _e7.scale;
    let _e9 = r_1;
    return _e9;
}

fn glint_at_layers(i: i32) -> Layer {
    var i_1: i32;

    i_1 = i;
    let _e17 = i_1;
    let _e19 = uniforms.layers[_e17];
    let _e20 = glint_load_Layer(_e19);
    return _e20;
}

fn main_1() {
    var world: vec4<f32>;

    let _e18 = uniforms.uModel;
    let _e19 = aPos_1;
    world = (_e18 * vec4<f32>(_e19.x, _e19.y, _e19.z, 1f));
    let _e27 = world;
    vWorld = _e27.xyz;
    let _e29 = uniforms.uModel;
    let _e39 = aNormal_1;
    vNormal = (mat3x3<f32>(_e29[0].xyz, _e29[1].xyz, _e29[2].xyz) * _e39);
    let _e41 = aUv_1;
    vUv = _e41;
    let _e43 = uniforms.uViewProjection;
    let _e44 = world;
    gl_Position = (_e43 * _e44);
    let _e47 = gl_Position;
    let _e49 = gl_Position;
    gl_Position.z = ((_e47.z + _e49.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPos: vec3<f32>, @location(1) aNormal: vec3<f32>, @location(2) aUv: vec2<f32>) -> VertexOutput {
    aPos_1 = aPos;
    aNormal_1 = aNormal;
    aUv_1 = aUv;
    main_1();
    let _e31 = vWorld;
    let _e33 = vNormal;
    let _e35 = vUv;
    let _e37 = gl_Position;
    return VertexOutput(_e31, _e33, _e35, _e37);
}
