struct FragmentOutput {
    @location(0) FragColor: vec4<f32>,
}

var<private> TexCoords_1: vec2<f32>;
var<private> uvTransform_c0_1: vec2<f32>;
var<private> uvTransform_c1_1: vec2<f32>;
var<private> uvTransform_c2_1: vec2<f32>;
var<private> uvTransform: mat3x2<f32>;
var<private> FragColor: vec4<f32>;

fn main_1() {
    let _e6 = uvTransform_c0_1;
    let _e7 = uvTransform_c1_1;
    let _e8 = uvTransform_c2_1;
    uvTransform = mat3x2<f32>(vec2<f32>(_e6.x, _e6.y), vec2<f32>(_e7.x, _e7.y), vec2<f32>(_e8.x, _e8.y));
    let _e19 = uvTransform;
    let _e20 = TexCoords_1;
    let _e25 = (_e19 * vec3<f32>(_e20.x, _e20.y, 1f));
    FragColor = vec4<f32>(_e25.x, _e25.y, 0f, 1f);
    return;
}

@fragment 
fn main(@location(0) TexCoords: vec2<f32>, @location(1) @interpolate(flat) uvTransform_c0_: vec2<f32>, @location(2) @interpolate(flat) uvTransform_c1_: vec2<f32>, @location(3) @interpolate(flat) uvTransform_c2_: vec2<f32>) -> FragmentOutput {
    TexCoords_1 = TexCoords;
    uvTransform_c0_1 = uvTransform_c0_;
    uvTransform_c1_1 = uvTransform_c1_;
    uvTransform_c2_1 = uvTransform_c2_;
    main_1();
    let _e21 = FragColor;
    return FragmentOutput(_e21);
}
