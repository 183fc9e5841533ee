struct Uniforms {
    m2_: array<vec4<f32>, 2>,
    m3_: mat3x3<f32>,
    m4_: mat4x4<f32>,
    m23_: mat2x3<f32>,
    m32_: array<vec4<f32>, 3>,
    m42_: array<vec4<f32>, 4>,
    m24_: mat2x4<f32>,
    m34_: mat3x4<f32>,
}

struct VertexOutput {
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var a: vec2<f32>;
    var b: vec3<f32>;
    var c: vec4<f32>;

    let _e19 = uniforms.m2_[0];
    let _e20 = _e19.xy;
    let _e23 = uniforms.m2_[1];
    let _e24 = _e23.xy;
    let _e32 = p_1;
    let _e37 = uniforms.m32_[0];
    let _e38 = _e37.xy;
    let _e41 = uniforms.m32_[1];
    let _e42 = _e41.xy;
    let _e45 = uniforms.m32_[2];
    let _e46 = _e45.xy;
    let _e57 = p_1;
    let _e63 = uniforms.m42_[0];
    let _e64 = _e63.xy;
    let _e67 = uniforms.m42_[1];
    let _e68 = _e67.xy;
    let _e71 = uniforms.m42_[2];
    let _e72 = _e71.xy;
    let _e75 = uniforms.m42_[3];
    let _e76 = _e75.xy;
    let _e90 = p_1;
    a = (((mat2x2<f32>(vec2<f32>(_e20.x, _e20.y), vec2<f32>(_e24.x, _e24.y)) * _e32.xy) + (mat3x2<f32>(vec2<f32>(_e38.x, _e38.y), vec2<f32>(_e42.x, _e42.y), vec2<f32>(_e46.x, _e46.y)) * _e57.xyz)) + (mat4x2<f32>(vec2<f32>(_e64.x, _e64.y), vec2<f32>(_e68.x, _e68.y), vec2<f32>(_e72.x, _e72.y), vec2<f32>(_e76.x, _e76.y)) * _e90));
    let _e94 = uniforms.m3_;
    let _e95 = p_1;
    let _e98 = uniforms.m23_;
    let _e99 = p_1;
    b = ((_e94 * _e95.xyz) + (_e98 * _e99.xy));
    let _e104 = uniforms.m4_;
    let _e105 = p_1;
    let _e107 = uniforms.m24_;
    let _e108 = a;
    let _e111 = uniforms.m34_;
    let _e112 = b;
    c = (((_e104 * _e105) + (_e107 * _e108)) + (_e111 * _e112));
    let _e117 = c;
    let _e121 = uniforms.m2_[0];
    let _e122 = _e121.xy;
    let _e125 = uniforms.m2_[1];
    let _e126 = _e125.xy;
    let _e138 = uniforms.m32_[0];
    let _e139 = _e138.xy;
    let _e142 = uniforms.m32_[1];
    let _e143 = _e142.xy;
    let _e146 = uniforms.m32_[2];
    let _e147 = _e146.xy;
    gl_Position = (_e117 + vec4<f32>(mat2x2<f32>(vec2<f32>(_e122.x, _e122.y), vec2<f32>(_e126.x, _e126.y))[1].x, mat2x2<f32>(vec2<f32>(_e122.x, _e122.y), vec2<f32>(_e126.x, _e126.y))[1].y, mat3x2<f32>(vec2<f32>(_e139.x, _e139.y), vec2<f32>(_e143.x, _e143.y), vec2<f32>(_e147.x, _e147.y))[2].x, mat3x2<f32>(vec2<f32>(_e139.x, _e139.y), vec2<f32>(_e143.x, _e143.y), vec2<f32>(_e147.x, _e147.y))[2].y));
    let _e166 = gl_Position;
    let _e168 = gl_Position;
    gl_Position.z = ((_e166.z + _e168.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e21 = gl_Position;
    return VertexOutput(_e21);
}
