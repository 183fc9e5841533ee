struct Uniforms {
    glint_gl_NormalMatrix: mat3x3<f32>,
    glint_gl_TextureMatrix: array<mat4x4<f32>, 4>,
    glint_gl_ModelViewProjectionMatrix: mat4x4<f32>,
}

struct VertexOutput {
    @location(0) glint_gl_FrontColor: vec4<f32>,
    @location(1) glint_gl_TexCoord: vec4<f32>,
    @location(2) glint_gl_TexCoord_1: vec4<f32>,
    @location(3) glint_gl_TexCoord_2: vec4<f32>,
    @location(4) glint_gl_TexCoord_3: vec4<f32>,
    @location(5) n: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> glint_gl_Vertex_1: vec4<f32>;
var<private> glint_gl_Normal_1: vec3<f32>;
var<private> glint_gl_Color_1: vec4<f32>;
var<private> glint_gl_MultiTexCoord0_1: vec4<f32>;
var<private> glint_gl_MultiTexCoord5_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> glint_gl_FrontColor: vec4<f32>;
var<private> glint_gl_TexCoord: array<vec4<f32>, 4>;
var<private> n: vec3<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e14 = uniforms.glint_gl_NormalMatrix;
    let _e15 = glint_gl_Normal_1;
    n = normalize((_e14 * _e15));
    let _e18 = glint_gl_Color_1;
    glint_gl_FrontColor = _e18;
    let _e23 = uniforms.glint_gl_TextureMatrix[0];
    let _e24 = glint_gl_MultiTexCoord0_1;
    glint_gl_TexCoord[0i] = (_e23 * _e24);
    let _e28 = glint_gl_MultiTexCoord5_1;
    glint_gl_TexCoord[1i] = _e28;
    let _e30 = uniforms.glint_gl_ModelViewProjectionMatrix;
    let _e31 = glint_gl_Vertex_1;
    gl_Position = (_e30 * _e31);
    let _e34 = gl_Position;
    let _e36 = gl_Position;
    gl_Position.z = ((_e34.z + _e36.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) glint_gl_Vertex: vec4<f32>, @location(1) glint_gl_Normal: vec3<f32>, @location(2) glint_gl_Color: vec4<f32>, @location(3) glint_gl_MultiTexCoord0_: vec4<f32>, @location(4) glint_gl_MultiTexCoord5_: vec4<f32>) -> VertexOutput {
    glint_gl_Vertex_1 = glint_gl_Vertex;
    glint_gl_Normal_1 = glint_gl_Normal;
    glint_gl_Color_1 = glint_gl_Color;
    glint_gl_MultiTexCoord0_1 = glint_gl_MultiTexCoord0_;
    glint_gl_MultiTexCoord5_1 = glint_gl_MultiTexCoord5_;
    main_1();
    let _e33 = glint_gl_FrontColor;
    let _e36 = glint_gl_TexCoord[0];
    let _e38 = glint_gl_TexCoord[1];
    let _e40 = glint_gl_TexCoord[2];
    let _e42 = glint_gl_TexCoord[3];
    let _e44 = n;
    let _e46 = gl_Position;
    return VertexOutput(_e33, _e36, _e38, _e40, _e42, _e44, _e46);
}
