struct Uniforms {
    AmbientProduct: vec4<f32>,
    DiffuseProduct: vec4<f32>,
    SpecularProduct: vec4<f32>,
    ModelView: mat4x4<f32>,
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
    var ambient: vec4<f32>;
    var cos_theta: f32;
    var diffuse: vec4<f32>;
    var cos_phi: f32;
    var specular: vec4<f32>;

    let _e17 = uniforms.ModelView;
    let _e18 = vPosition_1;
    pos = (_e17 * _e18).xyz;
    let _e22 = uniforms.LightPosition;
    let _e24 = pos;
    L = normalize((_e22.xyz - _e24));
    let _e28 = pos;
    E = normalize(-(_e28));
    let _e32 = L;
    let _e33 = E;
    H = normalize((_e32 + _e33));
    let _e37 = uniforms.ModelView;
    let _e38 = vNormal_1;
    N = normalize((_e37 * vec4<f32>(_e38.x, _e38.y, _e38.z, 0f))).xyz;
    let _e48 = uniforms.AmbientProduct;
    ambient = _e48;
    let _e50 = L;
    let _e51 = N;
    cos_theta = max(dot(_e50, _e51), 0f);
    let _e56 = cos_theta;
    let _e57 = uniforms.DiffuseProduct;
    diffuse = (_e56 * _e57);
    let _e60 = N;
    let _e61 = H;
    let _e65 = uniforms.Shininess;
    cos_phi = pow(max(dot(_e60, _e61), 0f), _e65);
    let _e68 = cos_phi;
    let _e69 = uniforms.SpecularProduct;
    specular = (_e68 * _e69);
    let _e72 = L;
    let _e73 = N;
    if (dot(_e72, _e73) < 0f) {
        specular = vec4<f32>(0f, 0f, 0f, 1f);
    }
    let _e83 = uniforms.Projection;
    let _e84 = uniforms.ModelView;
    let _e86 = vPosition_1;
    gl_Position = ((_e83 * _e84) * _e86);
    let _e88 = ambient;
    let _e89 = diffuse;
    let _e91 = specular;
    color = ((_e88 + _e89) + _e91);
    color.w = 1f;
    let _e96 = gl_Position;
    let _e98 = gl_Position;
    gl_Position.z = ((_e96.z + _e98.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) vPosition: vec4<f32>, @location(1) vNormal: vec3<f32>) -> VertexOutput {
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    let _e25 = color;
    let _e27 = gl_Position;
    return VertexOutput(_e25, _e27);
}
