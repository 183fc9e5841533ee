// The lecture's per-vertex Blinn-Phong program written by hand in WGSL: the baseline for the
// frame time of the GLSL program glint compiles (same uniform block, same vertex layout, the
// same GL-to-wgpu depth remap), in BENCHMARKS.md.

struct Uniforms {
    ambient_product: vec4<f32>,
    diffuse_product: vec4<f32>,
    specular_product: vec4<f32>,
    model_view: mat4x4<f32>,
    projection: mat4x4<f32>,
    light_position: vec4<f32>,
    shininess: f32,
}

@group(0) @binding(0) var<uniform> u: Uniforms;

struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
}

@vertex
fn vs_main(@location(0) v_position: vec4<f32>, @location(1) v_normal: vec3<f32>) -> VertexOutput {
    let pos = (u.model_view * v_position).xyz;
    let l = normalize(u.light_position.xyz - pos);
    let e = normalize(-pos);
    let h = normalize(l + e);
    let n = normalize(u.model_view * vec4<f32>(v_normal, 0.0)).xyz;
    let ln = dot(l, n);
    let diffuse = max(ln, 0.0) * u.diffuse_product;
    var specular = pow(max(dot(n, h), 0.0), u.shininess) * u.specular_product;
    if ln < 0.0 {
        specular = vec4<f32>(0.0, 0.0, 0.0, 1.0);
    }
    var out: VertexOutput;
    out.position = u.projection * u.model_view * v_position;
    out.position.z = (out.position.z + out.position.w) * 0.5;
    out.color = vec4<f32>((u.ambient_product + diffuse + specular).xyz, 1.0);
    return out;
}

@fragment
fn fs_main(@location(0) color: vec4<f32>) -> @location(0) vec4<f32> {
    return color;
}
