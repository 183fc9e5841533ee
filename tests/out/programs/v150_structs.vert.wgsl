struct Material {
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    shininess: f32,
}

struct Light {
    position: vec4<f32>,
    color: vec3<f32>,
    enabled: bool,
    falloff: array<f32, 2>,
}

struct Scene {
    key: Light,
    skew: array<vec2<f32>, 2>,
}

struct glint_std140_Light {
    position: vec4<f32>,
    color: vec3<f32>,
    enabled: u32,
    falloff: array<vec4<f32>, 2>,
}

struct glint_std140_Scene {
    key: glint_std140_Light,
    skew: array<vec4<f32>, 2>,
}

struct Uniforms {
    material: Material,
    lights: array<glint_std140_Light, 2>,
    scene: glint_std140_Scene,
}

struct VertexOutput {
    @location(0) c: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
var<private> n_1: vec3<f32>;
var<private> c: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn glint_load_Light(v: glint_std140_Light) -> Light {
    var v_1: glint_std140_Light;
    var r: Light;

    v_1 = v;
    let _e7 = v_1;
    r.position = _e7.position;
    let _e10 = v_1;
    r.color = _e10.color;
    let _e13 = v_1;
    r.enabled = (_e13.enabled != 0u);
    let _e23 = v_1.falloff[0];
    r.falloff[0i] = _e23.x;
    let _e31 = v_1.falloff[1];
    r.falloff[1i] = _e31.x;
    let _e33 = r;
    return _e33;
}

fn glint_load_Scene(v_2: glint_std140_Scene) -> Scene {
    var v_3: glint_std140_Scene;
    var r_1: Scene;

    v_3 = v_2;
    let _e7 = v_3;
    let _e9 = glint_load_Light(_e7.key);
    r_1.key = _e9;
    let _e16 = v_3.skew[0];
    r_1.skew[0i] = _e16.xy;
    let _e24 = v_3.skew[1];
    r_1.skew[1i] = _e24.xy;
    let _e26 = r_1;
    return _e26;
}

fn glint_at_lights(i: i32) -> Light {
    var i_1: i32;

    i_1 = i;
    let _e11 = i_1;
    let _e13 = uniforms.lights[_e11];
    let _e14 = glint_load_Light(_e13);
    return _e14;
}

fn main_1() {
    var sum: vec4<f32>;
    var i_2: i32 = 0i;
    var k: Light;

    let _e9 = uniforms.material;
    sum = _e9.ambient;
    loop {
        let _e14 = i_2;
        if !((_e14 < 2i)) {
            break;
        }
        {
            let _e21 = i_2;
            let _e23 = glint_at_lights(i32(_e21));
            if _e23.enabled {
                let _e25 = sum;
                let _e26 = uniforms.material;
                let _e28 = i_2;
                let _e30 = glint_at_lights(i32(_e28));
                let _e38 = n_1;
                let _e39 = i_2;
                let _e41 = glint_at_lights(i32(_e39));
                let _e49 = i_2;
                let _e51 = glint_at_lights(i32(_e49));
                sum = (_e25 + (((_e26.diffuse * vec4<f32>(_e30.color.x, _e30.color.y, _e30.color.z, 1f)) * max(dot(_e38, _e41.position.xyz), 0f)) * _e51.falloff[1]));
            }
        }
        continuing {
            let _e18 = i_2;
            i_2 = (_e18 + 1i);
        }
    }
    let _e56 = uniforms.scene;
    let _e57 = glint_load_Scene(_e56);
    k = _e57.key;
    let _e60 = sum;
    let _e61 = k;
    let _e63 = uniforms.material;
    let _e68 = uniforms.scene;
    let _e69 = glint_load_Scene(_e68);
    let _e73 = uniforms.scene;
    let _e74 = glint_load_Scene(_e73);
    c = ((_e60 + (_e61.position * _e63.shininess)) + vec4<f32>(_e69.skew[0].x, _e69.skew[0].y, _e74.skew[1].x, _e74.skew[1].y));
    let _e84 = p_1;
    gl_Position = _e84;
    let _e86 = gl_Position;
    let _e88 = gl_Position;
    gl_Position.z = ((_e86.z + _e88.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>, @location(1) n: vec3<f32>) -> VertexOutput {
    p_1 = p;
    n_1 = n;
    main_1();
    let _e17 = c;
    let _e19 = gl_Position;
    return VertexOutput(_e17, _e19);
}
