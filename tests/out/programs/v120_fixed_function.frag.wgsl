// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> glint_gl_FrontColor_1: vec4<f32>;
var<private> glint_gl_TexCoord_4: array<vec4<f32>, 4>;
var<private> n_1: vec3<f32>;
@group(0) @binding(1) 
var tex: texture_2d<f32>;
@group(0) @binding(2) 
var tex_sampler: sampler;

fn main_1() {
    let _e6 = glint_gl_FrontColor_1;
    let _e9 = glint_gl_TexCoord_4[0];
    let _e11 = textureSample(tex, tex_sampler, _e9.xy);
    let _e13 = n_1;
    fragColor = ((_e6 * _e11) * max(_e13.z, 0f));
    return;
}

@fragment 
fn main(@location(0) glint_gl_FrontColor: vec4<f32>, @location(1) glint_gl_TexCoord: vec4<f32>, @location(2) glint_gl_TexCoord_1: vec4<f32>, @location(3) glint_gl_TexCoord_2: vec4<f32>, @location(4) glint_gl_TexCoord_3: vec4<f32>, @location(5) n: vec3<f32>) -> FragmentOutput {
    glint_gl_FrontColor_1 = glint_gl_FrontColor;
    glint_gl_TexCoord_4[0] = glint_gl_TexCoord;
    glint_gl_TexCoord_4[1] = glint_gl_TexCoord_1;
    glint_gl_TexCoord_4[2] = glint_gl_TexCoord_2;
    glint_gl_TexCoord_4[3] = glint_gl_TexCoord_3;
    n_1 = n;
    main_1();
    let _e26 = fragColor;
    return FragmentOutput(_e26);
}
