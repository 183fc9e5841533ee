struct Pair {
    first: f32,
    second: vec2<f32>,
}

struct VertexOutput {
    @location(0) weights: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec4<f32>;
var<private> weights: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn bump(x: ptr<function, f32>, by: f32) {
    var by_1: f32;

    by_1 = by;
    let _e5 = (*x);
    let _e6 = by_1;
    (*x) = (_e5 + _e6);
    return;
}

fn fill(v: ptr<function, vec2<f32>>) {
    (*v) = vec2<f32>(0.25f, 0.75f);
    return;
}

fn twice(a: ptr<function, f32>, b: ptr<function, f32>) {
    let _e4 = (*a);
    (*b) = (_e4 * 2f);
    let _e7 = (*a);
    (*a) = (_e7 + 1f);
    return;
}

fn main_1() {
    var w: vec4<f32> = vec4(0f);
    var a_1: array<f32, 3> = array<f32, 3>(1f, 2f, 3f);
    var p: Pair = Pair(0.5f, vec2(0f));
    var i: i32 = 0i;
    var local: f32;
    var local_1: f32;
    var local_2: f32;
    var local_3: vec2<f32>;
    var local_4: f32;
    var local_5: f32;
    var local_6: f32;
    var local_7: f32;

    let _e15 = w;
    let _e17 = position_1;
    let _e104 = w.y;
    local = _e104;
    bump((&local), _e17.x);
    let _e105 = local;
    w.y = _e105;
    let _e107 = a_1[1i];
    local_1 = _e107;
    bump((&local_1), 0.5f);
    let _e108 = local_1;
    a_1[1i] = _e108;
    loop {
        let _e30 = i;
        if !((_e30 < 3i)) {
            break;
        }
        {
            let _e37 = position_1;
            if (_e37.y > 0f) {
                let _e41 = i;
                let _e44 = i;
                let _e46 = i;
                let _e110 = a_1[_e46];
                local_2 = _e110;
                bump((&local_2), f32(_e44));
                let _e111 = local_2;
                a_1[_e46] = _e111;
            }
        }
        continuing {
            let _e34 = i;
            i = (_e34 + 1i);
        }
    }
    let _e49 = p;
    let _e113 = p.second;
    local_3 = _e113;
    fill((&local_3));
    let _e114 = local_3;
    p.second = _e114;
    let _e53 = w;
    let _e55 = w;
    let _e116 = w.x;
    local_4 = _e116;
    let _e118 = w.z;
    local_5 = _e118;
    twice((&local_4), (&local_5));
    let _e119 = local_4;
    w.x = _e119;
    let _e120 = local_5;
    w.z = _e120;
    let _e61 = p;
    let _e122 = p.first;
    local_6 = _e122;
    let _e124 = a_1[2i];
    local_7 = _e124;
    twice((&local_6), (&local_7));
    let _e125 = local_6;
    p.first = _e125;
    let _e126 = local_7;
    a_1[2i] = _e126;
    let _e71 = w;
    let _e74 = a_1[0];
    let _e77 = a_1[1];
    let _e80 = a_1[2];
    let _e81 = p;
    let _e85 = p;
    weights = ((_e71 + vec4<f32>(_e74, _e77, _e80, _e81.first)) + vec4<f32>(_e85.second.x, _e85.second.y, 0f, 0f));
    let _e94 = position_1;
    gl_Position = _e94;
    let _e96 = gl_Position;
    let _e98 = gl_Position;
    gl_Position.z = ((_e96.z + _e98.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec4<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e7 = weights;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
