struct Uniforms {
    glint_gl_NormalMatrix: mat3x3<f32>,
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
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> glint_gl_FrontColor: vec4<f32>;
var<private> glint_gl_TexCoord: array<vec4<f32>, 4>;
var<private> n: vec3<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e11 = uniforms.glint_gl_NormalMatrix;
    let _e12 = glint_gl_Normal_1;
    n = normalize((_e11 * _e12));
    let _e15 = glint_gl_Color_1;
    glint_gl_FrontColor = _e15;
    let _e18 = glint_gl_MultiTexCoord0_1;
    glint_gl_TexCoord[0i] = _e18;
    let _e20 = uniforms.glint_gl_ModelViewProjectionMatrix;
    let _e21 = glint_gl_Vertex_1;
    gl_Position = (_e20 * _e21);
    let _e24 = gl_Position;
    let _e26 = gl_Position;
    gl_Position.z = ((_e24.z + _e26.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) glint_gl_Vertex: vec4<f32>, @location(1) glint_gl_Normal: vec3<f32>, @location(2) glint_gl_Color: vec4<f32>, @location(3) glint_gl_MultiTexCoord0_: vec4<f32>) -> VertexOutput {
    glint_gl_Vertex_1 = glint_gl_Vertex;
    glint_gl_Normal_1 = glint_gl_Normal;
    glint_gl_Color_1 = glint_gl_Color;
    glint_gl_MultiTexCoord0_1 = glint_gl_MultiTexCoord0_;
    main_1();
    let _e27 = glint_gl_FrontColor;
    let _e30 = glint_gl_TexCoord[0];
    let _e32 = glint_gl_TexCoord[1];
    let _e34 = glint_gl_TexCoord[2];
    let _e36 = glint_gl_TexCoord[3];
    let _e38 = n;
    let _e40 = gl_Position;
    return VertexOutput(_e27, _e30, _e32, _e34, _e36, _e38, _e40);
}
