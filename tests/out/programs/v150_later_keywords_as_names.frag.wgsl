struct Uniforms {
    glint_patch: f32,
}

struct FragmentOutput {
    @location(0) c: vec4<f32>,
}

var<private> glint_sample_1: vec4<f32>;
var<private> c: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    var glint_buffer: array<vec3<f32>, 3>;
    var glint_precise: f32;

    let _e7 = glint_sample_1;
    glint_buffer[0i] = _e7.xyz;
    let _e9 = uniforms.glint_patch;
    glint_precise = (_e9 * 2f);
    let _e15 = glint_buffer[0];
    let _e16 = glint_precise;
    let _e17 = (_e15 * _e16);
    c = vec4<f32>(_e17.x, _e17.y, _e17.z, 1f);
    return;
}

@fragment 
fn main(@location(0) glint_sample: vec4<f32>) -> FragmentOutput {
    glint_sample_1 = glint_sample;
    main_1();
    let _e9 = c;
    return FragmentOutput(_e9);
}
