struct Uniforms {
    ModelView: mat4x4<f32>,
    LightPosition: vec4<f32>,
    Projection: mat4x4<f32>,
    AmbientProduct: vec4<f32>,
    DiffuseProduct: vec4<f32>,
    SpecularProduct: vec4<f32>,
    Shininess: f32,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> fN_1: vec3<f32>;
var<private> fL_1: vec3<f32>;
var<private> fE_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    var N: vec3<f32>;
    var E: vec3<f32>;
    var L: vec3<f32>;
    var R: vec3<f32>;
    var ambient: vec4<f32>;
    var Kd: f32;
    var diffuse: vec4<f32>;
    var Ks: f32;
    var specular: vec4<f32>;

    let _e18 = fN_1;
    N = normalize(_e18);
    let _e21 = fE_1;
    E = normalize(_e21);
    let _e24 = fL_1;
    L = normalize(_e24);
    let _e27 = L;
    let _e29 = N;
    R = reflect(-(_e27), _e29);
    let _e32 = uniforms.AmbientProduct;
    ambient = _e32;
    let _e34 = L;
    let _e35 = N;
    Kd = max(dot(_e34, _e35), 0f);
    let _e40 = Kd;
    let _e41 = uniforms.DiffuseProduct;
    diffuse = (_e40 * _e41);
    let _e44 = R;
    let _e45 = E;
    let _e49 = uniforms.Shininess;
    Ks = pow(max(dot(_e44, _e45), 0f), _e49);
    let _e52 = Ks;
    let _e53 = uniforms.SpecularProduct;
    specular = (_e52 * _e53);
    let _e56 = L;
    let _e57 = N;
    if (dot(_e56, _e57) < 0f) {
        specular = vec4<f32>(0f, 0f, 0f, 1f);
    }
    let _e66 = ambient;
    let _e67 = diffuse;
    let _e69 = specular;
    fragColor = ((_e66 + _e67) + _e69);
    fragColor.w = 1f;
    return;
}

@fragment 
fn main(@location(0) fN: vec3<f32>, @location(2) fL: vec3<f32>, @location(1) fE: vec3<f32>) -> FragmentOutput {
    fN_1 = fN;
    fL_1 = fL;
    fE_1 = fE;
    main_1();
    let _e29 = fragColor;
    return FragmentOutput(_e29);
}
