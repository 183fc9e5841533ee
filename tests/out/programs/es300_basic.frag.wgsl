struct Uniforms {
    u_worldViewProjection: mat4x4<f32>,
    u_world: mat4x4<f32>,
    u_reverseLightDirection: vec3<f32>,
    u_color: vec4<f32>,
}

struct FragmentOutput {
    @location(0) outColor: vec4<f32>,
}

var<private> v_normal_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> outColor: vec4<f32>;

fn main_1() {
    var normal: vec3<f32>;
    var light: f32;

    let _e10 = v_normal_1;
    normal = normalize(_e10);
    let _e13 = normal;
    let _e14 = uniforms.u_reverseLightDirection;
    light = dot(_e13, _e14);
    let _e17 = uniforms.u_color;
    outColor = _e17;
    let _e18 = outColor;
    let _e20 = outColor;
    let _e22 = light;
    let _e23 = (_e20.xyz * _e22);
    outColor.x = _e23.x;
    outColor.y = _e23.y;
    outColor.z = _e23.z;
    return;
}

@fragment 
fn main(@location(0) v_normal: vec3<f32>) -> FragmentOutput {
    v_normal_1 = v_normal;
    main_1();
    let _e15 = outColor;
    return FragmentOutput(_e15);
}
