struct glint_gl_FogParameters {
    color: vec4<f32>,
    density: f32,
    start: f32,
    end: f32,
    scale: f32,
}

struct glint_gl_MaterialParameters {
    emission: vec4<f32>,
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    shininess: f32,
}

struct glint_gl_LightModelParameters {
    ambient: vec4<f32>,
}

struct glint_gl_LightSourceParameters {
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    position: vec4<f32>,
    halfVector: vec4<f32>,
    spotDirection: vec3<f32>,
    spotExponent: f32,
    spotCutoff: f32,
    spotCosCutoff: f32,
    constantAttenuation: f32,
    linearAttenuation: f32,
    quadraticAttenuation: f32,
}

struct glint_gl_LightProducts {
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
}

struct glint_gl_LightModelProducts {
    sceneColor: vec4<f32>,
}

struct Uniforms {
    glint_gl_ModelViewMatrix: mat4x4<f32>,
    glint_gl_NormalMatrix: mat3x3<f32>,
    glint_gl_FrontMaterial: glint_gl_MaterialParameters,
    glint_gl_LightModel: glint_gl_LightModelParameters,
    glint_gl_LightSource: array<glint_gl_LightSourceParameters, 8>,
    glint_gl_FrontLightProduct: array<glint_gl_LightProducts, 8>,
    glint_gl_BackMaterial: glint_gl_MaterialParameters,
    glint_gl_BackLightProduct: array<glint_gl_LightProducts, 8>,
    glint_gl_ModelViewMatrixInverse: mat4x4<f32>,
    glint_gl_ModelViewProjectionMatrix: mat4x4<f32>,
    glint_gl_Fog: glint_gl_FogParameters,
    glint_gl_FrontLightModelProduct: glint_gl_LightModelProducts,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

const glint_gl_MaxLights: i32 = 8i;

var<private> fragColor: vec4<f32>;
var<private> glint_gl_FrontColor_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> glint_gl_FogFragCoord_1: f32;
var<private> glint_gl_FrontSecondaryColor_1: vec4<f32>;
var<private> normal_1: vec3<f32>;
var<private> eyePos_1: vec3<f32>;

fn main_1() {
    var linear: f32;
    var expo: f32;
    var f: f32;
    var lit: vec4<f32>;
    var i: i32 = 0i;

    let _e31 = uniforms.glint_gl_Fog;
    let _e33 = glint_gl_FogFragCoord_1;
    let _e35 = uniforms.glint_gl_Fog;
    linear = clamp(((_e31.end - _e33) * _e35.scale), 0f, 1f);
    let _e42 = uniforms.glint_gl_Fog;
    let _e45 = glint_gl_FogFragCoord_1;
    expo = exp((-(_e42.density) * _e45));
    let _e49 = linear;
    let _e50 = expo;
    f = min(_e49, _e50);
    let _e53 = glint_gl_FrontColor_1;
    let _e54 = glint_gl_FrontSecondaryColor_1;
    let _e56 = uniforms.glint_gl_FrontLightModelProduct;
    let _e61 = normal_1;
    let _e63 = eyePos_1;
    let _e64 = (normalize(_e61) + _e63);
    lit = (((_e53 + _e54) + (_e56.sceneColor * 0f)) + (vec4<f32>(_e64.x, _e64.y, _e64.z, 0f) * 0f));
    loop {
        let _e76 = i;
        if !((_e76 < glint_gl_MaxLights)) {
            break;
        }
        {
            let _e82 = lit;
            let _e83 = i;
            let _e85 = uniforms.glint_gl_LightSource[_e83];
            lit = (_e82 + (_e85.ambient * 0f));
        }
        continuing {
            let _e79 = i;
            i = (_e79 + 1i);
        }
    }
    let _e90 = uniforms.glint_gl_Fog;
    let _e92 = lit;
    let _e93 = f;
    fragColor = mix(_e90.color, _e92, vec4(_e93));
    return;
}

@fragment 
fn main(@location(0) glint_gl_FrontColor: vec4<f32>, @location(3) glint_gl_FogFragCoord: f32, @location(2) glint_gl_FrontSecondaryColor: vec4<f32>, @location(4) normal: vec3<f32>, @location(5) eyePos: vec3<f32>) -> FragmentOutput {
    glint_gl_FrontColor_1 = glint_gl_FrontColor;
    glint_gl_FogFragCoord_1 = glint_gl_FogFragCoord;
    glint_gl_FrontSecondaryColor_1 = glint_gl_FrontSecondaryColor;
    normal_1 = normal;
    eyePos_1 = eyePos;
    main_1();
    let _e49 = fragColor;
    return FragmentOutput(_e49);
}
