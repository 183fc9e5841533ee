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

struct FragmentOutput {
    @location(0) o: vec4<f32>,
}

var<private> o: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e20 = uniforms.m2_[0];
    let _e21 = _e20.xy;
    let _e24 = uniforms.m2_[1];
    let _e25 = _e24.xy;
    let _e37 = uniforms.m2_[0];
    let _e38 = _e37.xy;
    let _e41 = uniforms.m2_[1];
    let _e42 = _e41.xy;
    o = vec4<f32>(mat2x2<f32>(vec2<f32>(_e21.x, _e21.y), vec2<f32>(_e25.x, _e25.y))[0].x, mat2x2<f32>(vec2<f32>(_e21.x, _e21.y), vec2<f32>(_e25.x, _e25.y))[0].y, mat2x2<f32>(vec2<f32>(_e38.x, _e38.y), vec2<f32>(_e42.x, _e42.y))[1].x, mat2x2<f32>(vec2<f32>(_e38.x, _e38.y), vec2<f32>(_e42.x, _e42.y))[1].y);
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e19 = o;
    return FragmentOutput(_e19);
}
