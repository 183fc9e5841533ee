struct Uniforms {
    weights: array<vec4<f32>, 4>,
    offsets: array<vec4<f32>, 3>,
    dirs: array<vec3<f32>, 2>,
    colors: array<vec4<f32>, 2>,
    ids: array<vec4<i32>, 3>,
    rots: array<vec4<f32>, 4>,
    flags: array<vec4<u32>, 2>,
}

struct VertexOutput {
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_VertexIndex_1: u32;
var<private> gl_Position: vec4<f32>;

fn glint_at_weights(i: i32) -> f32 {
    var i_1: i32;

    i_1 = i;
    let _e17 = i_1;
    let _e19 = uniforms.weights[_e17];
    return _e19.x;
}

fn glint_at_offsets(i_2: i32) -> vec2<f32> {
    var i_3: i32;

    i_3 = i_2;
    let _e17 = i_3;
    let _e19 = uniforms.offsets[_e17];
    return _e19.xy;
}

fn glint_at_ids(i_4: i32) -> i32 {
    var i_5: i32;

    i_5 = i_4;
    let _e17 = i_5;
    let _e19 = uniforms.ids[_e17];
    return _e19.x;
}

fn glint_at_rots(i_6: i32) -> mat2x2<f32> {
    var i_7: i32;

    i_7 = i_6;
    let _e18 = i_7;
    let _e23 = uniforms.rots[((2i * _e18) + 0i)];
    let _e24 = _e23.xy;
    let _e26 = i_7;
    let _e31 = uniforms.rots[((2i * _e26) + 1i)];
    let _e32 = _e31.xy;
    return mat2x2<f32>(vec2<f32>(_e24.x, _e24.y), vec2<f32>(_e32.x, _e32.y));
}

fn glint_at_flags(i_8: i32) -> bool {
    var i_9: i32;

    i_9 = i_8;
    let _e17 = i_9;
    let _e19 = uniforms.flags[_e17];
    return (_e19.x != 0u);
}

fn main_1() {
    var w: f32 = 0f;
    var k: i32 = 0i;
    var o: vec2<f32>;
    var d: vec3<f32>;
    var local: f32;
    var f: f32;

    loop {
        let _e19 = k;
        if !((_e19 < 4i)) {
            break;
        }
        let _e26 = w;
        let _e27 = k;
        let _e29 = glint_at_weights(i32(_e27));
        w = (_e26 + _e29);
        continuing {
            let _e23 = k;
            k = (_e23 + 1i);
        }
    }
    let _e34 = glint_at_offsets(0i);
    let _e35 = gl_VertexIndex_1;
    let _e40 = glint_at_offsets(i32((i32(_e35) % 3i)));
    let _e44 = glint_at_rots(1i);
    let _e47 = glint_at_offsets(2i);
    o = ((_e34 + _e40) + (_e44 * _e47));
    let _e53 = uniforms.dirs[1];
    let _e56 = glint_at_ids(2i);
    d = (_e53 * f32(_e56));
    let _e62 = glint_at_flags(1i);
    if _e62 {
        local = 1f;
    } else {
        local = 0f;
    }
    let _e66 = local;
    f = _e66;
    let _e69 = p_1;
    let _e70 = w;
    let _e72 = o;
    let _e73 = d;
    let _e75 = f;
    let _e82 = uniforms.colors[1];
    gl_Position = (((_e69 * _e70) + vec4<f32>(_e72.x, _e72.y, _e73.x, _e75)) + _e82);
    let _e85 = gl_Position;
    let _e87 = gl_Position;
    gl_Position.z = ((_e85.z + _e87.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>, @builtin(vertex_index) gl_VertexIndex: u32) -> VertexOutput {
    p_1 = p;
    gl_VertexIndex_1 = gl_VertexIndex;
    main_1();
    let _e21 = gl_Position;
    return VertexOutput(_e21);
}
