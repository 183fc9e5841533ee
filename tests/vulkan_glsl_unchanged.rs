//! Property: GLSL 450 that naga already takes (explicit locations and bindings, std140 blocks)
//! comes out of glint's lowering with the same meaning: naga's WGSL for glint's lowered source
//! equals naga's WGSL for the input itself.

use proptest::prelude::*;

/// A vec4-valued expression over the block's members and the inputs.
fn expr() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        (0usize..3).prop_map(|i| format!("u.v{i}")),
        (0usize..2).prop_map(|i| format!("a{i}")),
        (0usize..3).prop_map(|i| format!("vec4(u.f{i})")),
        (-4i32..5).prop_map(|k| format!("vec4({}.5)", k)),
        Just("(u.m * a0)".to_string()),
    ];
    leaf.prop_recursive(4, 24, 2, |inner| {
        prop_oneof![
            (
                inner.clone(),
                inner.clone(),
                prop_oneof![Just("+"), Just("-"), Just("*")]
            )
                .prop_map(|(a, b, op)| format!("({a} {op} {b})")),
            (
                inner.clone(),
                prop_oneof![Just("abs"), Just("normalize"), Just("fract")]
            )
                .prop_map(|(a, f)| format!("{f}({a})")),
            (
                inner.clone(),
                inner.clone(),
                prop_oneof![Just("max"), Just("min")]
            )
                .prop_map(|(a, b, f)| format!("{f}({a}, {b})")),
            (inner.clone(), inner).prop_map(|(a, b)| format!("vec4(dot({a}, {b}))")),
        ]
    })
}

fn naga_wgsl(src: &str) -> Result<String, String> {
    let module = naga::front::glsl::Frontend::default()
        .parse(
            &naga::front::glsl::Options::from(naga::ShaderStage::Vertex),
            src,
        )
        .map_err(|e| format!("{e:?}"))?;
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(&module)
    .map_err(|e| format!("{e:?}"))?;
    naga::back::wgsl::write_string(&module, &info, naga::back::wgsl::WriterFlags::empty())
        .map_err(|e| e.to_string())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn lowering_vulkan_glsl_leaves_nagas_output_unchanged(e in expr(), out_loc in 0u32..4) {
        let src = format!(
            "#version 450\n\
             layout(location = 0) in vec4 a0;\n\
             layout(location = 1) in vec4 a1;\n\
             layout(location = {out_loc}) out vec4 v_color;\n\
             layout(std140, set = 0, binding = 0) uniform Block {{\n    vec4 v0;\n    float f0;\n    vec4 v1;\n    float f1;\n    float f2;\n    vec4 v2;\n    mat4 m;\n}} u;\n\
             void main() {{\n    v_color = {e};\n    gl_Position = a0 + a1;\n}}\n"
        );
        let direct = naga_wgsl(&src);
        prop_assume!(direct.is_ok());
        let mut files = glint_core::Files::new();
        let input = files.add_stage("p.vert", src.clone(), glint_core::Stage::Vertex);
        let c = glint_core::compile_program(
            &files,
            &[input],
            &glint_core::Options::default(),
        )
        .map_err(|d| TestCaseError::fail(glint_core::render(&files, &d, glint_core::MessageFormat::Human, false)))?;
        prop_assert_eq!(c.stages[0].wgsl.as_ref(), Some(direct.as_ref().expect("checked")), "for\n{}", src);
    }
}
