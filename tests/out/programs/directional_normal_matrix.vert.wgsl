struct Uniforms {
    AmbientProduct: vec4<f32>,
    DiffuseProduct: vec4<f32>,
    SpecularProduct: vec4<f32>,
    ModelView: mat4x4<f32>,
    NormalMatrix: mat3x3<f32>,
    Projection: mat4x4<f32>,
    LightPosition: vec4<f32>,
    Shininess: f32,
}

struct VertexOutput {
    @location(0) color: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> vPosition_1: vec4<f32>;
var<private> vNormal_1: vec3<f32>;
var<private> color: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var pos: vec3<f32>;
    var L: vec3<f32>;
    var E: vec3<f32>;
    var H: vec3<f32>;
    var N: vec3<f32>;
    var nl: f32;
    var local: vec4<f32>;
    var specular: vec4<f32>;

    let _e19 = uniforms.ModelView;
    let _e20 = vPosition_1;
    pos = (_e19 * _e20).xyz;
    let _e24 = uniforms.LightPosition;
    let _e26 = uniforms.LightPosition;
    let _e28 = pos;
    L = normalize((_e24.xyz - (_e26.w * _e28)));
    let _e33 = pos;
    E = normalize(-(_e33));
    let _e37 = L;
    let _e38 = E;
    H = normalize((_e37 + _e38));
    let _e42 = uniforms.NormalMatrix;
    let _e43 = vNormal_1;
    N = normalize((_e42 * _e43));
    let _e47 = L;
    let _e48 = N;
    nl = dot(_e47, _e48);
    let _e51 = nl;
    if (_e51 > 0f) {
        let _e54 = N;
        let _e55 = H;
        let _e59 = uniforms.Shininess;
        let _e61 = uniforms.SpecularProduct;
        local = (pow(max(dot(_e54, _e55), 0f), _e59) * _e61);
    } else {
        local = vec4(0f);
    }
    let _e66 = local;
    specular = _e66;
    let _e69 = uniforms.Projection;
    let _e70 = uniforms.ModelView;
    let _e72 = vPosition_1;
    gl_Position = ((_e69 * _e70) * _e72);
    let _e74 = uniforms.AmbientProduct;
    let _e75 = nl;
    let _e78 = uniforms.DiffuseProduct;
    let _e81 = specular;
    color = ((_e74 + (max(_e75, 0f) * _e78)) + _e81);
    color.w = 1f;
    let _e86 = gl_Position;
    let _e88 = gl_Position;
    gl_Position.z = ((_e86.z + _e88.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) vPosition: vec4<f32>, @location(1) vNormal: vec3<f32>) -> VertexOutput {
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    let _e27 = color;
    let _e29 = gl_Position;
    return VertexOutput(_e27, _e29);
}
