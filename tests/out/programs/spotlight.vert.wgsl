struct Uniforms {
    AmbientProduct: vec4<f32>,
    DiffuseProduct: vec4<f32>,
    SpecularProduct: vec4<f32>,
    ModelView: mat4x4<f32>,
    Projection: mat4x4<f32>,
    LightPosition: vec4<f32>,
    SpotDirection: vec3<f32>,
    SpotCutoff: f32,
    SpotExponent: f32,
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
    var cosPhi: f32;
    var local: f32;
    var spot: f32;
    var diffuse: vec4<f32>;
    var specular: vec4<f32>;

    let _e23 = uniforms.ModelView;
    let _e24 = vPosition_1;
    pos = (_e23 * _e24).xyz;
    let _e28 = uniforms.LightPosition;
    let _e30 = pos;
    L = normalize((_e28.xyz - _e30));
    let _e34 = pos;
    E = normalize(-(_e34));
    let _e38 = L;
    let _e39 = E;
    H = normalize((_e38 + _e39));
    let _e43 = uniforms.ModelView;
    let _e44 = vNormal_1;
    N = normalize((_e43 * vec4<f32>(_e44.x, _e44.y, _e44.z, 0f))).xyz;
    let _e54 = L;
    let _e56 = uniforms.SpotDirection;
    cosPhi = dot(-(_e54), normalize(_e56));
    let _e60 = cosPhi;
    let _e61 = uniforms.SpotCutoff;
    if (_e60 >= cos(_e61)) {
        let _e64 = cosPhi;
        let _e67 = uniforms.SpotExponent;
        local = pow(max(_e64, 0f), _e67);
    } else {
        local = 0f;
    }
    let _e71 = local;
    spot = _e71;
    let _e73 = L;
    let _e74 = N;
    let _e78 = uniforms.DiffuseProduct;
    diffuse = (max(dot(_e73, _e74), 0f) * _e78);
    let _e81 = N;
    let _e82 = H;
    let _e86 = uniforms.Shininess;
    let _e88 = uniforms.SpecularProduct;
    specular = (pow(max(dot(_e81, _e82), 0f), _e86) * _e88);
    let _e91 = L;
    let _e92 = N;
    if (dot(_e91, _e92) < 0f) {
        specular = vec4(0f);
    }
    let _e99 = uniforms.Projection;
    let _e100 = uniforms.ModelView;
    let _e102 = vPosition_1;
    gl_Position = ((_e99 * _e100) * _e102);
    let _e104 = uniforms.AmbientProduct;
    let _e105 = spot;
    let _e106 = diffuse;
    let _e107 = specular;
    color = (_e104 + (_e105 * (_e106 + _e107)));
    color.w = 1f;
    let _e114 = gl_Position;
    let _e116 = gl_Position;
    gl_Position.z = ((_e114.z + _e116.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) vPosition: vec4<f32>, @location(1) vNormal: vec3<f32>) -> VertexOutput {
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    let _e31 = color;
    let _e33 = gl_Position;
    return VertexOutput(_e31, _e33);
}
