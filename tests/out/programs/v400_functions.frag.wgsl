struct Uniforms {
    model: mat4x4<f32>,
    viewProj: mat4x4<f32>,
    eye: vec3<f32>,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> world_1: vec3<f32>;
var<private> color: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn fresnel(v: vec3<f32>, n: vec3<f32>, power: f32) -> f32 {
    var v_1: vec3<f32>;
    var n_1: vec3<f32>;
    var power_1: f32;

    v_1 = v;
    n_1 = n;
    power_1 = power;
    let _e15 = v_1;
    let _e16 = n_1;
    let _e21 = power_1;
    return pow((1f - max(dot(_e15, _e16), 0f)), _e21);
}

fn main_1() {
    var v_2: vec3<f32>;

    let _e8 = uniforms.eye;
    let _e9 = world_1;
    v_2 = normalize((_e8 - _e9));
    let _e13 = v_2;
    let _e19 = fresnel(_e13, vec3<f32>(0f, 1f, 0f), 5f);
    let _e20 = vec3(_e19);
    color = vec4<f32>(_e20.x, _e20.y, _e20.z, 1f);
    return;
}

@fragment 
fn main(@location(0) world: vec3<f32>) -> FragmentOutput {
    world_1 = world;
    main_1();
    let _e13 = color;
    return FragmentOutput(_e13);
}
