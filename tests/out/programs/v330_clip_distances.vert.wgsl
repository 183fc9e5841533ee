enable clip_distances;

struct Uniforms {
    uModel: mat4x4<f32>,
    uViewProjection: mat4x4<f32>,
    uPlanes: array<vec4<f32>, 2>,
}

struct VertexOutput {
    @location(0) vWorld: vec3<f32>,
    @builtin(clip_distances) gl_ClipDistance: array<f32, 2>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> aPos_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> vWorld: vec3<f32>;
var<private> gl_ClipDistance: array<f32, 2>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var world: vec4<f32>;
    var i: i32 = 0i;

    let _e8 = uniforms.uModel;
    let _e9 = aPos_1;
    world = (_e8 * vec4<f32>(_e9.x, _e9.y, _e9.z, 1f));
    let _e17 = world;
    vWorld = _e17.xyz;
    loop {
        let _e21 = i;
        if !((_e21 < 2i)) {
            break;
        }
        {
            let _e29 = i;
            let _e31 = world;
            let _e32 = i;
            let _e34 = uniforms.uPlanes[_e32];
            gl_ClipDistance[_e29] = dot(_e31, _e34);
        }
        continuing {
            let _e25 = i;
            i = (_e25 + 1i);
        }
    }
    let _e37 = uniforms.uViewProjection;
    let _e38 = world;
    gl_Position = (_e37 * _e38);
    let _e41 = gl_Position;
    let _e43 = gl_Position;
    gl_Position.z = ((_e41.z + _e43.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPos: vec3<f32>) -> VertexOutput {
    aPos_1 = aPos;
    main_1();
    let _e3 = vWorld;
    let _e5 = gl_ClipDistance;
    let _e7 = gl_Position;
    return VertexOutput(_e3, _e5, _e7);
}
