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

struct glint_gl_FogParameters {
    color: vec4<f32>,
    density: f32,
    start: f32,
    end: f32,
    scale: f32,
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

struct VertexOutput {
    @location(0) glint_gl_FrontColor: vec4<f32>,
    @location(1) glint_gl_BackColor: vec4<f32>,
    @location(2) glint_gl_FrontSecondaryColor: vec4<f32>,
    @location(3) glint_gl_FogFragCoord: f32,
    @location(4) normal: vec3<f32>,
    @location(5) eyePos: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> glint_gl_Vertex_1: vec4<f32>;
var<private> glint_gl_Normal_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> glint_gl_FrontColor: vec4<f32>;
var<private> glint_gl_BackColor: vec4<f32>;
var<private> glint_gl_FrontSecondaryColor: vec4<f32>;
var<private> glint_gl_SecondaryColor_1: vec4<f32>;
var<private> glint_gl_FogFragCoord: f32;
var<private> glint_gl_ClipVertex: vec4<f32>;
var<private> normal: vec3<f32>;
var<private> eyePos: vec3<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var eye: vec4<f32>;
    var n: vec3<f32>;
    var color: vec4<f32>;
    var l0_: vec3<f32>;
    var d0_: f32;
    var s0_: f32;
    var toLight: vec3<f32>;
    var dist: f32;
    var l1_: vec3<f32>;
    var spot: f32;
    var att: f32 = 0f;

    let _e34 = uniforms.glint_gl_ModelViewMatrix;
    let _e35 = glint_gl_Vertex_1;
    eye = (_e34 * _e35);
    let _e38 = eye;
    eyePos = _e38.xyz;
    let _e40 = uniforms.glint_gl_NormalMatrix;
    let _e41 = glint_gl_Normal_1;
    normal = normalize((_e40 * _e41));
    let _e44 = normal;
    n = _e44;
    let _e46 = uniforms.glint_gl_FrontMaterial;
    let _e48 = uniforms.glint_gl_LightModel;
    let _e50 = uniforms.glint_gl_FrontMaterial;
    color = (_e46.emission + (_e48.ambient * _e50.ambient));
    let _e57 = uniforms.glint_gl_LightSource[0];
    l0_ = normalize(vec3<f32>(_e57.position.xyz));
    let _e63 = n;
    let _e64 = l0_;
    d0_ = max(dot(_e63, _e64), 0f);
    let _e69 = color;
    let _e72 = uniforms.glint_gl_FrontLightProduct[0];
    let _e76 = uniforms.glint_gl_FrontLightProduct[0];
    let _e78 = d0_;
    color = (_e69 + (_e72.ambient + (_e76.diffuse * _e78)));
    let _e82 = d0_;
    if (_e82 > 0f) {
        {
            let _e85 = n;
            let _e88 = uniforms.glint_gl_LightSource[0];
            let _e95 = uniforms.glint_gl_FrontMaterial;
            s0_ = pow(max(dot(_e85, normalize(_e88.halfVector.xyz)), 0f), _e95.shininess);
            let _e99 = color;
            let _e102 = uniforms.glint_gl_FrontLightProduct[0];
            let _e104 = s0_;
            color = (_e99 + (_e102.specular * _e104));
        }
    }
    let _e109 = uniforms.glint_gl_LightSource[1];
    let _e112 = eye;
    toLight = (_e109.position.xyz - _e112.xyz);
    let _e116 = toLight;
    dist = length(_e116);
    let _e119 = toLight;
    let _e120 = dist;
    l1_ = (_e119 / vec3(max(_e120, 0.000001f)));
    let _e126 = l1_;
    let _e130 = uniforms.glint_gl_LightSource[1];
    spot = dot(-(_e126), normalize(_e130.spotDirection));
    let _e137 = spot;
    let _e140 = uniforms.glint_gl_LightSource[1];
    if (_e137 >= _e140.spotCosCutoff) {
        {
            let _e143 = spot;
            let _e146 = uniforms.glint_gl_LightSource[1];
            let _e151 = uniforms.glint_gl_LightSource[1];
            let _e155 = uniforms.glint_gl_LightSource[1];
            let _e157 = dist;
            let _e162 = uniforms.glint_gl_LightSource[1];
            let _e164 = dist;
            let _e166 = dist;
            att = (pow(_e143, _e146.spotExponent) / ((_e151.constantAttenuation + (_e155.linearAttenuation * _e157)) + ((_e162.quadraticAttenuation * _e164) * _e166)));
        }
    }
    let _e170 = color;
    let _e171 = att;
    let _e174 = uniforms.glint_gl_LightSource[1];
    let _e177 = uniforms.glint_gl_FrontMaterial;
    let _e180 = n;
    let _e181 = l1_;
    color = (_e170 + (((_e171 * _e174.diffuse) * _e177.diffuse) * max(dot(_e180, _e181), 0f)));
    let _e187 = color;
    glint_gl_FrontColor = _e187;
    let _e188 = uniforms.glint_gl_BackMaterial;
    let _e192 = uniforms.glint_gl_BackLightProduct[0];
    glint_gl_BackColor = (_e188.diffuse * _e192.diffuse);
    let _e195 = glint_gl_SecondaryColor_1;
    glint_gl_FrontSecondaryColor = _e195;
    let _e196 = eyePos;
    let _e197 = uniforms.glint_gl_ModelViewMatrixInverse;
    let _e198 = eye;
    eyePos = (_e196 + ((_e197 * _e198).xyz * 0f));
    let _e204 = eye;
    glint_gl_FogFragCoord = abs(_e204.z);
    let _e207 = eye;
    glint_gl_ClipVertex = _e207;
    let _e209 = uniforms.glint_gl_ModelViewProjectionMatrix;
    let _e210 = glint_gl_Vertex_1;
    gl_Position = (_e209 * _e210);
    let _e213 = gl_Position;
    let _e215 = gl_Position;
    gl_Position.z = ((_e213.z + _e215.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) glint_gl_Vertex: vec4<f32>, @location(1) glint_gl_Normal: vec3<f32>, @location(2) glint_gl_SecondaryColor: vec4<f32>) -> VertexOutput {
    glint_gl_Vertex_1 = glint_gl_Vertex;
    glint_gl_Normal_1 = glint_gl_Normal;
    glint_gl_SecondaryColor_1 = glint_gl_SecondaryColor;
    main_1();
    let _e51 = glint_gl_FrontColor;
    let _e53 = glint_gl_BackColor;
    let _e55 = glint_gl_FrontSecondaryColor;
    let _e57 = glint_gl_FogFragCoord;
    let _e59 = normal;
    let _e61 = eyePos;
    let _e63 = gl_Position;
    return VertexOutput(_e51, _e53, _e55, _e57, _e59, _e61, _e63);
}
