struct Material {
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    shininess: f32,
}

struct Light {
    position: vec4<f32>,
    color: vec3<f32>,
    enabled: bool,
    falloff: array<f32, 2>,
}

struct Scene {
    key: Light,
    skew: array<vec2<f32>, 2>,
}

struct glint_std140_Light {
    position: vec4<f32>,
    color: vec3<f32>,
    enabled: u32,
    falloff: array<vec4<f32>, 2>,
}

struct glint_std140_Scene {
    key: glint_std140_Light,
    skew: array<vec4<f32>, 2>,
}

struct Uniforms {
    material: Material,
    lights: array<glint_std140_Light, 2>,
    scene: glint_std140_Scene,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> c_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn glint_load_Light(v: glint_std140_Light) -> Light {
    var v_1: glint_std140_Light;
    var r: Light;

    v_1 = v;
    let _e6 = v_1;
    r.position = _e6.position;
    let _e9 = v_1;
    r.color = _e9.color;
    let _e12 = v_1;
    r.enabled = (_e12.enabled != 0u);
    let _e22 = v_1.falloff[0];
    r.falloff[0i] = _e22.x;
    let _e30 = v_1.falloff[1];
    r.falloff[1i] = _e30.x;
    let _e32 = r;
    return _e32;
}

fn glint_load_Scene(v_2: glint_std140_Scene) -> Scene {
    var v_3: glint_std140_Scene;
    var r_1: Scene;

    v_3 = v_2;
    let _e6 = v_3;
    let _e8 = glint_load_Light(_e6.key);
    r_1.key = _e8;
    let _e15 = v_3.skew[0];
    r_1.skew[0i] = _e15.xy;
    let _e23 = v_3.skew[1];
    r_1.skew[1i] = _e23.xy;
    let _e25 = r_1;
    return _e25;
}

fn glint_at_lights(i: i32) -> Light {
    var i_1: i32;

    i_1 = i;
    let _e10 = i_1;
    let _e12 = uniforms.lights[_e10];
    let _e13 = glint_load_Light(_e12);
    return _e13;
}

fn main_1() {
    let _e8 = c_1;
    let _e9 = uniforms.material;
    fragColor = (_e8 + _e9.specular);
    return;
}

@fragment 
fn main(@location(0) c: vec4<f32>) -> FragmentOutput {
    c_1 = c;
    main_1();
    let _e13 = fragColor;
    return FragmentOutput(_e13);
}
