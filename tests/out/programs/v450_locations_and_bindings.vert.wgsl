struct Frame {
    viewProjection: mat4x4<f32>,
}

struct Object {
    model: mat4x4<f32>,
    tint: vec4<f32>,
}

struct VertexOutput {
    @location(0) outUV: vec2<f32>,
    @location(1) outTint: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(3) 
var<uniform> frame: Frame;
@group(0) @binding(1) 
var<uniform> object: Object;
var<private> inPosition_1: vec3<f32>;
var<private> inUV_1: vec2<f32>;
var<private> outUV: vec2<f32>;
var<private> outTint: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e12 = inUV_1;
    outUV = _e12;
    let _e13 = object;
    outTint = _e13.tint;
    let _e16 = frame;
    let _e18 = object;
    let _e21 = inPosition_1;
    gl_Position = ((_e16.viewProjection * _e18.model) * vec4<f32>(_e21.x, _e21.y, _e21.z, 1f));
    return;
}

@vertex 
fn main(@location(0) inPosition: vec3<f32>, @location(1) inUV: vec2<f32>) -> VertexOutput {
    inPosition_1 = inPosition;
    inUV_1 = inUV;
    main_1();
    let _e21 = outUV;
    let _e23 = outTint;
    let _e25 = gl_Position;
    return VertexOutput(_e21, _e23, _e25);
}
