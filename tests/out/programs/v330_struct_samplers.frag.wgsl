// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Material {
    tint: vec3<f32>,
    shininess: f32,
}

struct Detail {
    scale: f32,
    strength: f32,
    offset: vec2<f32>,
}

struct glint_std140_Detail {
    scale: f32,
    strength: f32,
    offset: vec2<f32>,
}

struct Uniforms {
    uModel: mat4x4<f32>,
    uViewProjection: mat4x4<f32>,
    material: Material,
    detailA: glint_std140_Detail,
    detailB: glint_std140_Detail,
    uViewPos: vec3<f32>,
    uLightPos: vec3<f32>,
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
var material_emission: texture_2d<f32>;
@group(0) @binding(6) 
var material_emission_sampler: sampler;
@group(0) @binding(7) 
var detailA_map: texture_2d<f32>;
@group(0) @binding(8) 
var detailA_map_sampler: sampler;
@group(0) @binding(9) 
var detailB_map: texture_2d<f32>;
@group(0) @binding(10) 
var detailB_map_sampler: sampler;
var<private> vWorld_1: vec3<f32>;
var<private> vNormal_1: vec3<f32>;
var<private> vUv_1: vec2<f32>;
var<private> fragColor: vec4<f32>;

fn glint_load_Detail(v: glint_std140_Detail) -> Detail {
    var v_1: glint_std140_Detail;
    var r: Detail;

    v_1 = v;
    let _e4 = v_1;
    r.scale = _e4.scale;
    let _e7 = v_1;
    r.strength = _e7.strength;
    let _e10 = v_1;
    r.offset = _e10.offset;
    let _e12 = r;
    return _e12;
}

fn detail(d: Detail, d_map: texture_2d<f32>, d_map_sampler: sampler) -> vec3<f32> {
    var d_1: Detail;

    d_1 = d;
    let _e32 = d_1;
    let _e34 = d_1;
    let _e38 = d_1;
    return (vec3((_e32.strength * _e34.scale)) + vec3<f32>(_e38.offset.x, _e38.offset.y, 0f));
}

fn main_1() {
    var n: vec3<f32>;
    var l: vec3<f32>;
    var v_2: vec3<f32>;
    var h: vec3<f32>;
    var base: vec3<f32>;
    var s: f32;
    var spec: vec3<f32>;
    var glow: vec3<f32>;
    var d_2: vec3<f32>;

    let _e28 = vNormal_1;
    n = normalize(_e28);
    let _e31 = uniforms.uLightPos;
    let _e32 = vWorld_1;
    l = normalize((_e31 - _e32));
    let _e36 = uniforms.uViewPos;
    let _e37 = vWorld_1;
    v_2 = normalize((_e36 - _e37));
    let _e41 = l;
    let _e42 = v_2;
    h = normalize((_e41 + _e42));
    let _e46 = vUv_1;
    let _e47 = textureSample(material_diffuse, material_diffuse_sampler, _e46);
    let _e49 = uniforms.material;
    base = (_e47.xyz * _e49.tint);
    let _e53 = n;
    let _e54 = h;
    let _e58 = uniforms.material;
    s = pow(max(dot(_e53, _e54), 0f), _e58.shininess);
    let _e62 = vUv_1;
    let _e63 = textureSample(material_specular, material_specular_sampler, _e62);
    let _e65 = s;
    spec = (_e63.xyz * _e65);
    let _e68 = vUv_1;
    let _e69 = textureSample(material_emission, material_emission_sampler, _e68);
    glow = _e69.xyz;
    let _e72 = vUv_1;
    let _e73 = uniforms.detailA;
    let _e74 = glint_load_Detail(_e73);
    let _e77 = textureSample(detailA_map, detailA_map_sampler, (_e72 * _e74.scale));
    let _e79 = uniforms.detailA;
    let _e80 = glint_load_Detail(_e79);
    let _e83 = vUv_1;
    let _e84 = uniforms.detailB;
    let _e85 = glint_load_Detail(_e84);
    let _e88 = uniforms.detailB;
    let _e89 = glint_load_Detail(_e88);
    let _e92 = textureSample(detailB_map, detailB_map_sampler, ((_e83 * _e85.scale) + _e89.offset));
    let _e94 = uniforms.detailB;
    let _e95 = glint_load_Detail(_e94);
    d_2 = ((_e77.xyz * _e80.strength) + (_e92.xyz * _e95.strength));
    let _e100 = base;
    let _e101 = n;
    let _e102 = l;
    let _e107 = spec;
    let _e109 = glow;
    let _e111 = d_2;
    let _e114 = ((((_e100 * max(dot(_e101, _e102), 0f)) + _e107) + _e109) + (_e111 * 0.1f));
    fragColor = vec4<f32>(_e114.x, _e114.y, _e114.z, 1f);
    return;
}

@fragment 
fn main(@location(0) vWorld: vec3<f32>, @location(1) vNormal: vec3<f32>, @location(2) vUv: vec2<f32>) -> FragmentOutput {
    vWorld_1 = vWorld;
    vNormal_1 = vNormal;
    vUv_1 = vUv;
    main_1();
    let _e49 = fragColor;
    return FragmentOutput(_e49);
}
