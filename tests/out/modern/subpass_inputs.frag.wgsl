struct Light {
    position: vec4<f32>,
    color: vec4<f32>,
}

struct FragmentOutput {
    @location(0) outColor: vec4<f32>,
}

@group(0) @binding(0) 
var inputPosition: texture_2d<f32>;
@group(0) @binding(1) 
var inputNormal: texture_2d<f32>;
@group(0) @binding(2) 
var inputMaterial: texture_multisampled_2d<u32>;
@group(0) @binding(3) 
var<uniform> light: Light;
var<private> outColor: vec4<f32>;
var<private> gl_FragCoord_1: vec4<f32>;

fn main_1() {
    var p: vec3<f32>;
    var n: vec3<f32>;
    var material: u32;
    var l: vec3<f32>;

    let _e10 = gl_FragCoord_1;
    let _e14 = textureLoad(inputPosition, vec2<i32>(_e10.xy), 0i);
    p = _e14.xyz;
    let _e17 = gl_FragCoord_1;
    let _e21 = textureLoad(inputNormal, vec2<i32>(_e17.xy), 0i);
    n = normalize(_e21.xyz);
    let _e25 = gl_FragCoord_1;
    let _e29 = textureLoad(inputMaterial, vec2<i32>(_e25.xy), 0i);
    let _e31 = gl_FragCoord_1;
    let _e35 = textureLoad(inputMaterial, vec2<i32>(_e31.xy), 1i);
    material = (_e29.x + _e35.x);
    let _e39 = light;
    let _e42 = p;
    l = normalize((_e39.position.xyz - _e42));
    let _e46 = light;
    let _e49 = n;
    let _e50 = l;
    let _e55 = material;
    let _e59 = ((_e46.color.xyz * max(dot(_e49, _e50), 0f)) * f32((_e55 & 1u)));
    outColor = vec4<f32>(_e59.x, _e59.y, _e59.z, 1f);
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>) -> FragmentOutput {
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    let _e16 = outColor;
    return FragmentOutput(_e16);
}
