struct Uniforms {
    model: mat4x4<f32>,
    viewProjection: mat4x4<f32>,
    lightDir: vec3<f32>,
}

struct FragmentOutput {
    @location(0) FragColor: vec4<f32>,
}

var<private> VS_OUT_normal_1: vec3<f32>;
var<private> VS_OUT_id_1: i32;
var<private> VS_OUT_uv_2: array<vec2<f32>, 2>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> FragColor: vec4<f32>;

fn main_1() {
    var normal: vec3<f32>;
    var d: f32;

    let _e10 = VS_OUT_normal_1;
    normal = normalize(_e10);
    let _e13 = normal;
    let _e14 = uniforms.lightDir;
    d = max(dot(_e13, -(_e14)), 0f);
    let _e20 = d;
    let _e24 = VS_OUT_uv_2[1];
    let _e29 = (vec3(_e20) + vec3<f32>(_e24.x, _e24.y, 0f));
    let _e30 = VS_OUT_id_1;
    FragColor = vec4<f32>(_e29.x, _e29.y, _e29.z, f32((_e30 & 1i)));
    return;
}

@fragment 
fn main(@location(0) VS_OUT_normal: vec3<f32>, @location(1) @interpolate(flat) VS_OUT_id: i32, @location(2) VS_OUT_uv: vec2<f32>, @location(3) VS_OUT_uv_1: vec2<f32>) -> FragmentOutput {
    VS_OUT_normal_1 = VS_OUT_normal;
    VS_OUT_id_1 = VS_OUT_id;
    VS_OUT_uv_2[0] = VS_OUT_uv;
    VS_OUT_uv_2[1] = VS_OUT_uv_1;
    main_1();
    let _e24 = FragColor;
    return FragmentOutput(_e24);
}
