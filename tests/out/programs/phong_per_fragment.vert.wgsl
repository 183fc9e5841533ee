struct Uniforms {
    ModelView: mat4x4<f32>,
    LightPosition: vec4<f32>,
    Projection: mat4x4<f32>,
    AmbientProduct: vec4<f32>,
    DiffuseProduct: vec4<f32>,
    SpecularProduct: vec4<f32>,
    Shininess: f32,
}

struct VertexOutput {
    @location(0) fN: vec3<f32>,
    @location(1) fE: vec3<f32>,
    @location(2) fL: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> vPosition_1: vec4<f32>;
var<private> vNormal_1: vec3<f32>;
var<private> fN: vec3<f32>;
var<private> fE: vec3<f32>;
var<private> fL: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e19 = uniforms.ModelView;
    let _e20 = vNormal_1;
    fN = (_e19 * vec4<f32>(_e20.x, _e20.y, _e20.z, 0f)).xyz;
    let _e28 = uniforms.ModelView;
    let _e29 = vPosition_1;
    fE = -((_e28 * _e29).xyz);
    let _e33 = uniforms.LightPosition;
    fL = _e33.xyz;
    let _e35 = uniforms.LightPosition;
    if (_e35.w != 0f) {
        let _e39 = uniforms.LightPosition;
        let _e41 = uniforms.ModelView;
        let _e42 = vPosition_1;
        fL = (_e39.xyz - (_e41 * _e42).xyz);
    }
    let _e47 = uniforms.Projection;
    let _e48 = uniforms.ModelView;
    let _e50 = vPosition_1;
    gl_Position = ((_e47 * _e48) * _e50);
    let _e53 = gl_Position;
    let _e55 = gl_Position;
    gl_Position.z = ((_e53.z + _e55.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) vPosition: vec4<f32>, @location(1) vNormal: vec3<f32>) -> VertexOutput {
    vPosition_1 = vPosition;
    vNormal_1 = vNormal;
    main_1();
    let _e29 = fN;
    let _e31 = fE;
    let _e33 = fL;
    let _e35 = gl_Position;
    return VertexOutput(_e29, _e31, _e33, _e35);
}
