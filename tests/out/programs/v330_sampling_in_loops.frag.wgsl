// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Uniforms {
    mvp: mat4x4<f32>,
    eye: vec3<f32>,
    heightScale: f32,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> uv_1: vec2<f32>;
var<private> viewDir_1: vec3<f32>;
var<private> color: vec4<f32>;
@group(0) @binding(1) 
var depthMap: texture_2d<f32>;
@group(0) @binding(2) 
var depthMap_sampler: sampler;
@group(0) @binding(3) 
var diffuseMap: texture_2d<f32>;
@group(0) @binding(4) 
var diffuseMap_sampler: sampler;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> layers: i32 = 16i;

fn main_1() {
    var layerDepth: f32;
    var current: f32 = 0f;
    var delta: vec2<f32>;
    var coords: vec2<f32>;
    var depth: f32;
    var c: vec4<f32>;

    let _e15 = layers;
    layerDepth = (1f / f32(_e15));
    let _e21 = viewDir_1;
    let _e23 = viewDir_1;
    let _e27 = uniforms.heightScale;
    let _e29 = layers;
    delta = (((_e21.xy / vec2(_e23.z)) * _e27) / vec2(f32(_e29)));
    let _e34 = uv_1;
    coords = _e34;
    let _e36 = coords;
    let _e37 = textureSample(depthMap, depthMap_sampler, _e36);
    depth = _e37.x;
    loop {
        let _e40 = current;
        let _e41 = depth;
        if !((_e40 < _e41)) {
            break;
        }
        {
            let _e44 = coords;
            let _e45 = delta;
            coords = (_e44 - _e45);
            let _e47 = coords;
            let _e48 = textureSample(depthMap, depthMap_sampler, _e47);
            depth = _e48.x;
            let _e50 = current;
            let _e51 = layerDepth;
            current = (_e50 + _e51);
        }
    }
    let _e53 = coords;
    let _e57 = coords;
    let _e62 = coords;
    let _e67 = coords;
    if ((((_e53.x > 1f) || (_e57.y > 1f)) || (_e62.x < 0f)) || (_e67.y < 0f)) {
        discard;
    }
    let _e72 = coords;
    let _e73 = textureSample(diffuseMap, diffuseMap_sampler, _e72);
    c = _e73;
    let _e75 = c;
    if (_e75.w > 0.5f) {
        let _e79 = c;
        let _e81 = c;
        let _e84 = coords;
        let _e86 = fwidth(_e84.x);
        let _e88 = (_e81.xyz * (1f + _e86));
        c.x = _e88.x;
        c.y = _e88.y;
        c.z = _e88.z;
    }
    let _e95 = c;
    color = _e95;
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>, @location(1) viewDir: vec3<f32>) -> FragmentOutput {
    uv_1 = uv;
    viewDir_1 = viewDir;
    main_1();
    let _e28 = color;
    return FragmentOutput(_e28);
}
