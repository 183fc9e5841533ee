struct Uniforms {
    glint_gl_ModelViewProjectionMatrix: mat4x4<f32>,
}

struct VertexOutput {
    @location(0) texel: vec2<f32>,
    @location(1) shadowCoord: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> glint_gl_Vertex_1: vec4<f32>;
var<private> glint_gl_MultiTexCoord0_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> texel: vec2<f32>;
var<private> shadowCoord: vec3<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e6 = glint_gl_MultiTexCoord0_1;
    texel = _e6.xy;
    let _e8 = glint_gl_Vertex_1;
    shadowCoord = ((_e8.xyz * 0.5f) + vec3(0.5f));
    let _e16 = uniforms.glint_gl_ModelViewProjectionMatrix;
    let _e17 = glint_gl_Vertex_1;
    gl_Position = (_e16 * _e17);
    let _e20 = gl_Position;
    let _e22 = gl_Position;
    gl_Position.z = ((_e20.z + _e22.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) glint_gl_Vertex: vec4<f32>, @location(1) glint_gl_MultiTexCoord0_: vec4<f32>) -> VertexOutput {
    glint_gl_Vertex_1 = glint_gl_Vertex;
    glint_gl_MultiTexCoord0_1 = glint_gl_MultiTexCoord0_;
    main_1();
    let _e15 = texel;
    let _e17 = shadowCoord;
    let _e19 = gl_Position;
    return VertexOutput(_e15, _e17, _e19);
}
