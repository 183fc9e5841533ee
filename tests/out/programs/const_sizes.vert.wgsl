struct Uniforms {
    taps: array<vec4<f32>, 5>,
    kernel: array<vec4<f32>, 4>,
}

struct VertexOutput {
    @builtin(position) gl_Position: vec4<f32>,
}

const N: i32 = 3i;
const M: i32 = 5i;

var<private> p_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn glint_at_kernel(i: i32) -> f32 {
    var i_1: i32;

    i_1 = i;
    let _e9 = i_1;
    let _e11 = uniforms.kernel[_e9];
    return _e11.x;
}

fn main_1() {
    var s: vec4<f32> = vec4(0f);
    var i_2: i32 = 0i;

    loop {
        let _e12 = i_2;
        if !((_e12 < M)) {
            break;
        }
        let _e18 = s;
        let _e19 = i_2;
        let _e21 = uniforms.taps[_e19];
        s = (_e18 + _e21);
        continuing {
            let _e15 = i_2;
            i_2 = (_e15 + 1i);
        }
    }
    let _e24 = p_1;
    let _e25 = s;
    let _e28 = glint_at_kernel(3i);
    gl_Position = (_e24 + (_e25 * _e28));
    let _e32 = gl_Position;
    let _e34 = gl_Position;
    gl_Position.z = ((_e32.z + _e34.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e13 = gl_Position;
    return VertexOutput(_e13);
}
