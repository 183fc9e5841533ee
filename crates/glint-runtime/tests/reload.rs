//! `Pipeline::reload`: the lecture's program edited on disk and compiled again at run time.
//! A new colour shows in the next frame; a syntax error keeps the old program and says where;
//! a changed uniform layout is refused naming the uniform.

mod support;

use glint_runtime::{render, Draw, Error};
use support::lecture_frames::setup;

fn reload_draws_the_edit_and_refuses_what_breaks_the_app() {
    let gpu = support::gpu();
    let dir = std::env::temp_dir().join(format!("glint-reload-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shaders/glsl");
    let (vert, frag) = (dir.join("lecture.vert"), dir.join("lecture.frag"));
    std::fs::copy(root.join("lecture.vert"), &vert).expect("copy");
    std::fs::copy(root.join("lecture.frag"), &frag).expect("copy");
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let (mut pipeline, mesh, binding) = setup(&gpu, false, 16, format, 32, 32);
    let frame = |p: &glint_runtime::Pipeline| {
        render(
            &gpu,
            &[Draw {
                pipeline: p,
                mesh: &mesh,
                binding: &binding,
            }],
            format,
            32,
            32,
            [0.0; 4],
        )
        .expect("a frame")
    };
    let before = frame(&pipeline);
    let layout = shaders::lecture::Uniforms::LAYOUT;
    let files = [vert.as_path(), frag.as_path()];

    // An edit that keeps the layout: every covered pixel is now pure green.
    let text = std::fs::read_to_string(&frag).expect("read");
    std::fs::write(
        &frag,
        text.replace(
            "gl_FragColor = color;",
            "gl_FragColor = vec4(0.0, 1.0, 0.0, color.a);",
        ),
    )
    .expect("write");
    pipeline
        .reload(&gpu, &files, layout)
        .expect("the edit reloads");
    let after = frame(&pipeline);
    let covered: Vec<usize> = (0..before.pixels.len())
        .filter(|&i| before.pixels[i][3] > 0.0)
        .collect();
    assert!(covered.len() > 100, "{} pixels covered", covered.len());
    for &i in &covered {
        assert_eq!(after.pixels[i], [0.0, 1.0, 0.0, 1.0], "pixel {i}");
        assert_ne!(before.pixels[i], after.pixels[i], "pixel {i}");
    }

    // A syntax error: refused with glint's diagnostic, the last program still draws.
    std::fs::write(
        &frag,
        text.replace("gl_FragColor = color;", "gl_FragColor = color"),
    )
    .expect("write");
    let e = pipeline
        .reload(&gpu, &files, layout)
        .expect_err("a syntax error");
    let message = e.to_string();
    assert!(matches!(e, Error::Reload(_)));
    assert!(message.contains("lecture.frag:9:1: error:"), "{message}");
    assert_eq!(frame(&pipeline).pixels, after.pixels);

    // A uniform's type changed: the app's struct no longer fits; refused naming it.
    std::fs::write(&frag, &text).expect("write");
    let vtext = std::fs::read_to_string(&vert).expect("read");
    std::fs::write(
        &vert,
        vtext
            .replace("uniform float Shininess;", "uniform vec2 Shininess;")
            .replace("Shininess )", "Shininess.x )"),
    )
    .expect("write");
    let e = pipeline
        .reload(&gpu, &files, layout)
        .expect_err("a layout change");
    assert!(
        e.to_string().contains("uniform 'Shininess' is vec2 at offset 192 (8 bytes) in the new shader, float at offset 192 (4 bytes) in the app's struct"),
        "{e}"
    );
    assert_eq!(frame(&pipeline).pixels, after.pixels);

    // Back to the lecture's text: the first frame again.
    std::fs::write(&vert, &vtext).expect("write");
    pipeline
        .reload(&gpu, &files, layout)
        .expect("the original reloads");
    assert_eq!(frame(&pipeline).pixels, before.pixels);
    let _ = std::fs::remove_dir_all(&dir);
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU)] reload_draws_the_edit_and_refuses_what_breaks_the_app,
}
