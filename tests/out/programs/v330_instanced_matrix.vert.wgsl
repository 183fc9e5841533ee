struct Uniforms {
    projection: mat4x4<f32>,
    view: mat4x4<f32>,
}

struct VertexOutput {
    @location(0) TexCoords: vec2<f32>,
    @location(1) @interpolate(flat) uvTransform_c0_: vec2<f32>,
    @location(2) @interpolate(flat) uvTransform_c1_: vec2<f32>,
    @location(3) @interpolate(flat) uvTransform_c2_: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> aPos_1: vec3<f32>;
var<private> aTexCoords_1: vec2<f32>;
var<private> aInstanceMatrix_c0_1: vec4<f32>;
var<private> aInstanceMatrix_c1_1: vec4<f32>;
var<private> aInstanceMatrix_c2_1: vec4<f32>;
var<private> aInstanceMatrix_c3_1: vec4<f32>;
var<private> aInstanceMatrix: mat4x4<f32>;
var<private> TexCoords: vec2<f32>;
var<private> uvTransform_c0_: vec2<f32>;
var<private> uvTransform_c1_: vec2<f32>;
var<private> uvTransform_c2_: vec2<f32>;
var<private> uvTransform: mat3x2<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e16 = aInstanceMatrix_c0_1;
    let _e17 = aInstanceMatrix_c1_1;
    let _e18 = aInstanceMatrix_c2_1;
    let _e19 = aInstanceMatrix_c3_1;
    aInstanceMatrix = mat4x4<f32>(vec4<f32>(_e16.x, _e16.y, _e16.z, _e16.w), vec4<f32>(_e17.x, _e17.y, _e17.z, _e17.w), vec4<f32>(_e18.x, _e18.y, _e18.z, _e18.w), vec4<f32>(_e19.x, _e19.y, _e19.z, _e19.w));
    let _e41 = aTexCoords_1;
    TexCoords = _e41;
    let _e44 = aInstanceMatrix[0];
    let _e45 = _e44.xy;
    let _e48 = aInstanceMatrix[1];
    let _e49 = _e48.xy;
    let _e52 = aInstanceMatrix[3];
    let _e53 = _e52.xy;
    uvTransform = mat3x2<f32>(vec2<f32>(_e45.x, _e45.y), vec2<f32>(_e49.x, _e49.y), vec2<f32>(_e53.x, _e53.y));
    let _e65 = uniforms.projection;
    let _e66 = uniforms.view;
    let _e68 = aInstanceMatrix;
    let _e70 = aPos_1;
    gl_Position = (((_e65 * _e66) * _e68) * vec4<f32>(_e70.x, _e70.y, _e70.z, 1f));
    let _e79 = uvTransform[0];
    uvTransform_c0_ = _e79;
    let _e82 = uvTransform[1];
    uvTransform_c1_ = _e82;
    let _e85 = uvTransform[2];
    uvTransform_c2_ = _e85;
    let _e87 = gl_Position;
    let _e89 = gl_Position;
    gl_Position.z = ((_e87.z + _e89.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPos: vec3<f32>, @location(2) aTexCoords: vec2<f32>, @location(3) aInstanceMatrix_c0_: vec4<f32>, @location(4) aInstanceMatrix_c1_: vec4<f32>, @location(5) aInstanceMatrix_c2_: vec4<f32>, @location(6) aInstanceMatrix_c3_: vec4<f32>) -> VertexOutput {
    aPos_1 = aPos;
    aTexCoords_1 = aTexCoords;
    aInstanceMatrix_c0_1 = aInstanceMatrix_c0_;
    aInstanceMatrix_c1_1 = aInstanceMatrix_c1_;
    aInstanceMatrix_c2_1 = aInstanceMatrix_c2_;
    aInstanceMatrix_c3_1 = aInstanceMatrix_c3_;
    main_1();
    let _e41 = TexCoords;
    let _e43 = uvTransform_c0_;
    let _e45 = uvTransform_c1_;
    let _e47 = uvTransform_c2_;
    let _e49 = gl_Position;
    return VertexOutput(_e41, _e43, _e45, _e47, _e49);
}
