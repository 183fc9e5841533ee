// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Material {
    shininess: f32,
}

struct Layer {
    scale: vec2<f32>,
}

struct glint_std140_Material {
    shininess: f32,
    glint_pad0_: f32,
    glint_pad1_: f32,
    glint_pad2_: f32,
}

struct glint_std140_Layer {
    scale: vec2<f32>,
    glint_pad0_: f32,
    glint_pad1_: f32,
}

struct Uniforms {
    uModel: mat4x4<f32>,
    uViewProjection: mat4x4<f32>,
    material: glint_std140_Material,
    layers: array<glint_std140_Layer, 2>,
    uLightPos: vec3<f32>,
    uViewPos: vec3<f32>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
@group(0) @binding(1) 
var material_diffuse: texture_2d<f32>;
@group(0) @binding(2) 
var material_diffuse_sampler: sampler;
@group(0) @binding(3) 
var material_specular: texture_2d<f32>;
@group(0) @binding(4) 
var material_specular_sampler: sampler;
@group(0) @binding(5) 
var layers_albedo_0_: texture_2d<f32>;
@group(0) @binding(6) 
var layers_albedo_0_sampler: sampler;
@group(0) @binding(7) 
var layers_albedo_1_: texture_2d<f32>;
@group(0) @binding(8) 
var layers_albedo_1_sampler: sampler;
var<private> vWorld_1: vec3<f32>;
var<private> vNormal_1: vec3<f32>;
var<private> vUv_1: vec2<f32>;
var<private> fragColor: vec4<f32>;

fn glint_load_Material(v: glint_std140_Material) -> Material {
    var v_1: glint_std140_Material;
    var r: Material;

    v_1 = v;
    let _e4 = v_1;
    r.shininess = _e4.shininess;
    let _e6 = r;
    return _e6;
}

fn glint_load_Layer(v_2: glint_std140_Layer) -> Layer {
    var v_3: glint_std140_Layer;
    var r_1: Layer;

    v_3 = v_2;
    let _e4 = v_3;
    r_1.scale = _e4.scale;
    let _e6 = r_1;
    return _e6;
}

fn glint_at_layers(i: i32) -> Layer {
    var i_1: i32;

    i_1 = i;
    let _e14 = i_1;
    let _e16 = uniforms.layers[_e14];
    let _e17 = glint_load_Layer(_e16);
    return _e17;
}

fn specularOf(m: Material, m_diffuse: texture_2d<f32>, m_diffuse_sampler: sampler, m_specular: texture_2d<f32>, m_specular_sampler: sampler, n: vec3<f32>, h: vec3<f32>) -> vec3<f32> {
    var m_1: Material;
    var n_1: vec3<f32>;
    var h_1: vec3<f32>;

    m_1 = m;
    n_1 = n;
    h_1 = h;
    let _e34 = vUv_1;
    let _e35 = textureSample(m_specular, m_specular_sampler, _e34);
    let _e37 = n_1;
    let _e38 = h_1;
    let _e42 = m_1;
    return (_e35.xyz * pow(max(dot(_e37, _e38), 0f), _e42.shininess));
}

fn shade(m_2: Material, m_diffuse_1: texture_2d<f32>, m_diffuse_sampler_1: sampler, m_specular_1: texture_2d<f32>, m_specular_sampler_1: sampler, n_2: vec3<f32>, l: vec3<f32>, v_4: vec3<f32>) -> vec3<f32> {
    var m_3: Material;
    var n_3: vec3<f32>;
    var l_1: vec3<f32>;
    var v_5: vec3<f32>;
    var h_2: vec3<f32>;

    m_3 = m_2;
    n_3 = n_2;
    l_1 = l;
    v_5 = v_4;
    let _e36 = l_1;
    let _e37 = v_5;
    h_2 = normalize((_e36 + _e37));
    let _e41 = vUv_1;
    let _e42 = textureSample(m_diffuse_1, m_diffuse_sampler_1, _e41);
    let _e44 = n_3;
    let _e45 = l_1;
    let _e50 = m_3;
    let _e51 = n_3;
    let _e52 = h_2;
    let _e53 = specularOf(_e50, m_diffuse_1, m_diffuse_sampler_1, m_specular_1, m_specular_sampler_1, _e51, _e52);
    return ((_e42.xyz * max(dot(_e44, _e45), 0f)) + _e53);
}

fn layer(x: Layer, x_albedo: texture_2d<f32>, x_albedo_sampler: sampler) -> vec3<f32> {
    var x_1: Layer;

    x_1 = x;
    let _e28 = vUv_1;
    let _e29 = x_1;
    let _e32 = textureSample(x_albedo, x_albedo_sampler, (_e28 * _e29.scale));
    return _e32.xyz;
}

fn main_1() {
    var n_4: vec3<f32>;
    var l_2: vec3<f32>;
    var v_6: vec3<f32>;
    var c: vec3<f32>;

    let _e24 = vNormal_1;
    n_4 = normalize(_e24);
    let _e27 = uniforms.uLightPos;
    let _e28 = vWorld_1;
    l_2 = normalize((_e27 - _e28));
    let _e32 = uniforms.uViewPos;
    let _e33 = vWorld_1;
    v_6 = normalize((_e32 - _e33));
    let _e37 = uniforms.material;
    let _e38 = glint_load_Material(_e37);
    let _e39 = n_4;
    let _e40 = l_2;
    let _e41 = v_6;
    let _e42 = shade(_e38, material_diffuse, material_diffuse_sampler, material_specular, material_specular_sampler, _e39, _e40, _e41);
    let _e45 = glint_at_layers(0i);
    let _e46 = layer(_e45, layers_albedo_0_, layers_albedo_0_sampler);
    let _e52 = glint_at_layers(1i);
    let _e53 = layer(_e52, layers_albedo_1_, layers_albedo_1_sampler);
    c = ((_e42 + (_e46 * 0.5f)) + (_e53 * 0.25f));
    let _e58 = c;
    fragColor = vec4<f32>(_e58.x, _e58.y, _e58.z, 1f);
    return;
}

@fragment 
fn main(@location(0) vWorld: vec3<f32>, @location(1) vNormal: vec3<f32>, @location(2) vUv: vec2<f32>) -> FragmentOutput {
    vWorld_1 = vWorld;
    vNormal_1 = vNormal;
    vUv_1 = vUv;
    main_1();
    let _e43 = fragColor;
    return FragmentOutput(_e43);
}
