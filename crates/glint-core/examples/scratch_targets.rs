use glint_core::{compile_program, Files, Options, Stage};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mut files = Files::new();
    let v = files.add_stage(
        &args[1],
        std::fs::read_to_string(&args[1]).unwrap(),
        Stage::Vertex,
    );
    let f = files.add_stage(
        &args[2],
        std::fs::read_to_string(&args[2]).unwrap(),
        Stage::Fragment,
    );
    let c = compile_program(&files, &[v, f], &Options::default()).unwrap();
    for s in &c.stages {
        let ns = match s.stage() {
            Stage::Vertex => naga::ShaderStage::Vertex,
            _ => naga::ShaderStage::Fragment,
        };
        for ver in [
            naga::back::glsl::Version::new_gles(300),
            naga::back::glsl::Version::Desktop(330),
        ] {
            let mut out = String::new();
            let opts = naga::back::glsl::Options {
                version: ver,
                writer_flags: naga::back::glsl::WriterFlags::empty(),
                ..Default::default()
            };
            let po = naga::back::glsl::PipelineOptions {
                shader_stage: ns,
                entry_point: "main".into(),
                multiview: None,
            };
            let mut w = naga::back::glsl::Writer::new(
                &mut out,
                &s.module,
                &s.info,
                &opts,
                &po,
                naga::proc::BoundsCheckPolicies::default(),
            )
            .unwrap();
            let r = w.write().unwrap();
            println!(
                "===== GLSL {ver:?} {:?}\n{out}\n{:?}\n{:?}",
                s.stage(),
                r.texture_mapping,
                r.uniforms
            );
        }
        let (msl, info) = naga::back::msl::write_string(
            &s.module,
            &s.info,
            &naga::back::msl::Options::default(),
            &naga::back::msl::PipelineOptions::default(),
        )
        .unwrap();
        println!("===== MSL\n{msl}\n{:?}", info.entry_point_names);
        let mut out = String::new();
        let o = naga::back::hlsl::Options::default();
        let po = naga::back::hlsl::PipelineOptions::default();
        let mut w = naga::back::hlsl::Writer::new(&mut out, &o, &po);
        let r = w.write(&s.module, &s.info, None).unwrap();
        println!("===== HLSL\n{out}\n{:?}", r.entry_point_names);
    }
}
