struct Uniforms {
    octaves: i32,
    persistence: f32,
    low: vec4<f32>,
    high: vec4<f32>,
}

struct VertexOutput {
    @location(0) height: f32,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec3<f32>;
var<private> height: f32;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn noise(p: vec2<f32>) -> f32 {
    var p_1: vec2<f32>;

    p_1 = p;
    let _e12 = p_1;
    return fract((sin(dot(_e12, vec2<f32>(12.9898f, 78.233f))) * 43758.547f));
}

fn main_1() {
    var h: f32 = 0f;
    var amp: f32 = 1f;
    var i: i32 = 0i;

    loop {
        let _e16 = i;
        let _e17 = uniforms.octaves;
        if !((_e16 < _e17)) {
            break;
        }
        {
            let _e20 = h;
            let _e21 = position_1;
            let _e23 = i;
            let _e26 = noise((_e21.xz * f32(_e23)));
            let _e27 = amp;
            h = (_e20 + (_e26 * _e27));
            let _e30 = amp;
            let _e31 = uniforms.persistence;
            amp = (_e30 * _e31);
            let _e33 = amp;
            if (_e33 < 0.01f) {
                break;
            }
            let _e36 = i;
            i = (_e36 + 1i);
        }
    }
    let _e39 = h;
    height = _e39;
    let _e41 = position_1;
    let _e43 = h;
    let _e44 = position_1;
    gl_Position = vec4<f32>(_e41.x, _e43, _e44.z, 1f);
    let _e49 = gl_Position;
    let _e51 = gl_Position;
    gl_Position.z = ((_e49.z + _e51.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e15 = height;
    let _e17 = gl_Position;
    return VertexOutput(_e15, _e17);
}
