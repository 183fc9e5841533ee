struct Uniforms {
    lightPos: array<vec4<f32>, 3>,
    fogDensity: f32,
}

struct VertexOutput {
    @location(0) fog: f32,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
var<private> fog: f32;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var s: vec4<f32> = vec4(0f);
    var i: i32 = 0i;

    loop {
        let _e11 = i;
        if !((_e11 < 3i)) {
            break;
        }
        let _e18 = s;
        let _e19 = i;
        let _e21 = uniforms.lightPos[_e19];
        s = (_e18 + _e21);
        continuing {
            let _e15 = i;
            i = (_e15 + 1i);
        }
    }
    let _e23 = uniforms.fogDensity;
    let _e24 = p_1;
    let _e27 = uniforms.fogDensity;
    let _e28 = p_1;
    fog = exp(-(((_e23 * _e24.z) * (_e27 * _e28.z))));
    let _e35 = p_1;
    let _e36 = s;
    gl_Position = (_e35 + (_e36 * 0f));
    let _e41 = gl_Position;
    let _e43 = gl_Position;
    gl_Position.z = ((_e41.z + _e43.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e11 = fog;
    let _e13 = gl_Position;
    return VertexOutput(_e11, _e13);
}
