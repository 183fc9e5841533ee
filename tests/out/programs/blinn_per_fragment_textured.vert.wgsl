struct Uniforms {
    ModelView: mat4x4<f32>,
    Projection: mat4x4<f32>,
    LightPosition: vec4<f32>,
    AmbientProduct: vec4<f32>,
    SpecularProduct: vec4<f32>,
    Shininess: f32,
}

struct VertexOutput {
    @location(0) fN: vec3<f32>,
    @location(1) fPos: vec3<f32>,
    @location(2) fUV: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> vPosition_1: vec4<f32>;
var<private> vNormal_1: vec3<f32>;
var<private> vTexCoord_1: vec2<f32>;
var<private> fN: vec3<f32>;
var<private> fPos: vec3<f32>;
var<private> fUV: vec2<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e18 = uniforms.ModelView;
    let _e28 = vNormal_1;
    fN = (mat3x3<f32>(_e18[0].xyz, _e18[1].xyz, _e18[2].xyz) * _e28);
    let _e30 = uniforms.ModelView;
    let _e31 = vPosition_1;
    fPos = (_e30 * _e31).xyz;
    let _e34 = vTexCoord_1;
    fUV = _e34;
    let _e36 = uniforms.Projection;
    let _e37 = uniforms.ModelView;
    let _e39 = vPosition_1;
    gl_Position = ((_e36 * _e37) * _e39);
    let _e42 = gl_Position;
    let _e44 = gl_Position;
    gl_Position.z = ((_e42.z + _e44.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) vPosition: vec4<f32>, @location(1) vNormal: vec3<f32>, @location(2) vTexCoord: vec2<f32>) -> VertexOutput {
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    vTexCoord_1 = vTexCoord;
    main_1();
    let _e31 = fN;
    let _e33 = fPos;
    let _e35 = fUV;
    let _e37 = gl_Position;
    return VertexOutput(_e31, _e33, _e35, _e37);
}
