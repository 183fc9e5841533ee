struct VertexOutput {
    @location(0) spread: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

const gain: f32 = 2f;

var<private> position_1: vec4<f32>;
var<private> spread: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn grey(v: f32) -> vec3<f32> {
    var v_1: f32;

    v_1 = v;
    let _e5 = v_1;
    return vec3(_e5);
}

fn main_1() {
    var k: f32;
    var w: f32;
    var n: i32 = 3i;
    var u: u32 = 2u;
    var on: bool;
    var s: vec4<f32>;
    var k_1: vec3<f32>;
    var t: f32 = 0f;
    var ni: vec2<i32>;
    var ui: vec3<u32>;
    var b: vec2<bool>;

    let _e3 = position_1;
    k = _e3.x;
    let _e6 = position_1;
    w = _e6.w;
    let _e13 = position_1;
    on = (_e13.y > 0f);
    let _e18 = k;
    let _e19 = w;
    let _e20 = vec2(_e19);
    let _e21 = k;
    s = (vec4<f32>(_e18, _e20.x, _e20.y, _e21) + vec4(2f));
    {
        let _e29 = position_1;
        k_1 = _e29.xyz;
        let _e32 = s;
        let _e34 = s;
        let _e36 = k_1;
        let _e38 = (_e34.xyz + _e36.xxx);
        s.x = _e38.x;
        s.y = _e38.y;
        s.z = _e38.z;
    }
    loop {
        let _e47 = t;
        if !((_e47 < 2f)) {
            break;
        }
        {
            let _e54 = s;
            let _e56 = s;
            let _e58 = t;
            let _e60 = (_e56.xy + vec2(_e58));
            s.x = _e60.x;
            s.y = _e60.y;
        }
        continuing {
            let _e51 = t;
            t = (_e51 + 1f);
        }
    }
    let _e65 = n;
    ni = vec2(_e65);
    let _e68 = u;
    ui = vec3(_e68);
    let _e71 = on;
    b = vec2(_e71);
    let _e74 = s;
    let _e75 = k;
    let _e76 = grey(_e75);
    let _e77 = ni;
    let _e85 = ui;
    let _e87 = vec3<f32>(_e85);
    let _e93 = b;
    let _e94 = b;
    let _e95 = vec2<f32>(_e93);
    let _e98 = vec2<f32>(_e94);
    spread = (((_e74 + vec4<f32>(_e76.x, _e76.y, _e76.z, f32(_e77.y))) + vec4<f32>(_e87.x, _e87.y, _e87.z, 0f)) + vec4<f32>(_e95.x, _e95.y, _e98.x, _e98.y));
    let _e104 = position_1;
    gl_Position = _e104;
    let _e106 = gl_Position;
    let _e108 = gl_Position;
    gl_Position.z = ((_e106.z + _e108.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec4<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e9 = spread;
    let _e11 = gl_Position;
    return VertexOutput(_e9, _e11);
}
