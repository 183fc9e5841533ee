struct Uniforms {
    mvp: mat4x4<f32>,
    palette: array<vec4<f32>, 4>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> vMaterial_1: i32;
var<private> vScreen_1: vec2<f32>;
var<private> vNormal_1: vec3<f32>;
var<private> vDepth_1: f32;
var<private> fragColor: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e9 = vMaterial_1;
    let _e11 = uniforms.palette[_e9];
    let _e12 = vNormal_1;
    let _e17 = vScreen_1;
    let _e18 = vDepth_1;
    fragColor = ((_e11 * max(_e12.z, 0f)) + vec4<f32>(_e17.x, _e17.y, _e18, 0f));
    return;
}

@fragment 
fn main(@location(0) @interpolate(flat) vMaterial: i32, @location(1) @interpolate(linear) vScreen: vec2<f32>, @location(2) vNormal: vec3<f32>, @location(3) vDepth: f32) -> FragmentOutput {
    vMaterial_1 = vMaterial;
    vScreen_1 = vScreen;
    vNormal_1 = vNormal;
    vDepth_1 = vDepth;
    main_1();
    let _e23 = fragColor;
    return FragmentOutput(_e23);
}
