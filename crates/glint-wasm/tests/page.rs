//! The playground in headless Chromium: the site built once by the code `cargo xtask
//! playground` runs (`xtask::build_playground`: the release wasm, wasm-bindgen's glue, the
//! page), served by `xtask::serve`, and driven by `tests/selftest.js`, which acts on the page
//! as a user would and writes what the page then shows as JSON.
//!
//! Chromium's `--dump-dom` prints the page once its load event fires: the script holds the
//! load with an image this test's second server answers only when the script asks, so the
//! page runs in real time (a virtual time budget would make `performance.now` virtual too,
//! and the timings the script records meaningless).

#![allow(clippy::print_stderr)] // the measured timings are printed for BENCHMARKS.md

use std::io::{BufRead as _, BufReader, Read as _};
use std::net::TcpListener;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::OnceLock;

use serde_json::Value;

const LECTURE_VERT: &str = include_str!("../../../shaders/glsl/lecture.vert");
const LECTURE_FRAG: &str = include_str!("../../../shaders/glsl/lecture.frag");

/// A program with two samplers, a colour and a scalar: red from `baseMap`, green from
/// `detailMap`, plus `Gain * TintColor` (the script sets Gain to 0).
const TEXTURED_VERT: &str = "#version 150
in vec3 position;
in vec2 texcoord;
out vec2 v_uv;
uniform mat4 mvp;
void main() { v_uv = texcoord; gl_Position = mvp * vec4(position, 1.0); }
";
/// Its warnings (W1006 on `gl_FragColor` and `texture2D`) put diagnostics and fixes, buttons
/// too, on the page.
const TEXTURED_FRAG: &str = "#version 150
in vec2 v_uv;
uniform sampler2D baseMap;
uniform sampler2D detailMap;
uniform vec4 TintColor;
uniform float Gain;
void main() {
    gl_FragColor = vec4(texture2D(baseMap, v_uv).r, texture2D(detailMap, v_uv).g, 0.0, 1.0) + Gain * TintColor;
}
";
const TEXTURED: &str = "vert=selftest/textured.vert&frag=selftest/textured.frag";

/// The built site and the port it is served on: built once for every test of the run.
fn site() -> &'static (PathBuf, u16) {
    static SITE: OnceLock<(PathBuf, u16)> = OnceLock::new();
    SITE.get_or_init(|| {
        let target = std::env::var_os("CARGO_TARGET_DIR")
            .map_or_else(|| xtask::workspace_root().join("target"), PathBuf::from);
        let options = xtask::BuildOptions::new(target.join("playground-test"));
        let dir = xtask::build_playground(&options).unwrap_or_else(|e| panic!("{e}"));
        // The page as the site has it, with the test's script after the page's own.
        let index = std::fs::read_to_string(dir.join("index.html")).expect("index.html");
        let test_page = index.replace(
            "</body>",
            "<script type=\"module\" src=\"selftest.js\"></script>\n</body>",
        );
        assert_ne!(test_page, index, "index.html has a </body>");
        std::fs::write(dir.join("selftest.html"), test_page).expect("selftest.html");
        std::fs::write(dir.join("selftest.js"), include_str!("selftest.js")).expect("selftest.js");
        let programs = dir.join("selftest");
        std::fs::create_dir_all(&programs).expect("selftest/");
        std::fs::write(programs.join("textured.vert"), TEXTURED_VERT).expect("textured.vert");
        std::fs::write(programs.join("textured.frag"), TEXTURED_FRAG).expect("textured.frag");
        let listener = TcpListener::bind("127.0.0.1:0").expect("a local port");
        let port = listener.local_addr().expect("an address").port();
        let served = dir.clone();
        std::thread::spawn(move || xtask::serve(&served, listener));
        (dir, port)
    })
}

/// Holds every request until one asks for `/release`, then drops them all (the held image
/// fails, the page's load event fires). Returns the port.
fn hold_server() -> u16 {
    let listener = TcpListener::bind("127.0.0.1:0").expect("a local port");
    let port = listener.local_addr().expect("an address").port();
    std::thread::spawn(move || {
        let mut held = Vec::new();
        for stream in listener.incoming() {
            let Ok(stream) = stream else { break };
            let mut line = String::new();
            let _ = BufReader::new(&stream).read_line(&mut line);
            if line.contains("/release") {
                break;
            }
            held.push(stream);
        }
    });
    port
}

/// Opens `selftest.html` with `query` (after `?`, without the hold port) and `hash`, and
/// returns what the script wrote.
fn run_page(query: &str, hash: &str) -> Value {
    let (_, port) = site();
    // One Chromium at a time: the timings the script records are not another's.
    static ONE: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _one = ONE
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let hold = hold_server();
    let url = format!("http://127.0.0.1:{port}/selftest.html?hold={hold}&{query}{hash}");
    let chromium = glint_testkit::tool_path("chromium").expect("the harness found chromium");
    let profile =
        std::env::temp_dir().join(format!("glint-playground-{}-{hold}", std::process::id()));
    let mut child = Command::new(chromium)
        .args([
            "--headless=new",
            "--no-sandbox",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--disable-gpu-sandbox",
            "--no-first-run",
            "--disable-extensions",
            // A script that never releases the load still ends.
            "--timeout=120000",
            "--window-size=1280,800",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(&url)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("chromium starts");
    let mut dom = String::new();
    child
        .stdout
        .take()
        .expect("stdout")
        .read_to_string(&mut dom)
        .expect("the DOM");
    let _ = child.wait();
    let _ = std::fs::remove_dir_all(&profile);
    let json = dom
        .split("<pre id=\"selftest\">")
        .nth(1)
        .and_then(|r| r.split("</pre>").next())
        .unwrap_or_else(|| {
            panic!(
                "no result in the page {url}:\n{}",
                &dom[..dom.len().min(3000)]
            )
        });
    let json = json
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&");
    let out: Value = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}: {json}"));
    assert_eq!(
        out["errors"],
        Value::Array(vec![]),
        "the script failed: {}",
        out["errors"]
    );
    assert_eq!(
        out["started"], true,
        "the page did not start: {}",
        out["initial"]["status"]
    );
    out
}

fn the_lecture(out: &Value) {
    assert_eq!(out["vertex"], "lecture.vert");
    assert_eq!(out["fragment"], "lecture.frag");
    assert_eq!(out["files"]["lecture.vert"], LECTURE_VERT);
    assert_eq!(out["files"]["lecture.frag"], LECTURE_FRAG);
    assert_eq!(out["files"].as_object().map(|f| f.len()), Some(2));
}

fn offset(layout: &Value, name: &str) -> Option<u64> {
    layout.as_array()?.iter().find(|m| m["name"] == name)?["offset"].as_u64()
}

/// The default page: the lecture compiles without error, its table shows the offsets, a
/// control changes the pixels, a typo is an error at its line, an include of another tab
/// compiles; the share link it makes opens the same program.
fn the_lecture_compiles_draws_reports_errors_and_shares() {
    let out = run_page("selftest=main", "");
    the_lecture(&out);
    let initial = &out["initial"];
    assert_eq!(initial["compile"], "ok", "{}", initial["status"]);
    assert_eq!(initial["errors"], Value::Array(vec![]));
    // The layout table's row: name, type, offset, size, strides.
    assert_eq!(initial["model_view"][0], "ModelView");
    assert_eq!(initial["model_view"][2], "48");
    assert_eq!(initial["model_view"][3], "64");
    assert_eq!(initial["model_view"][5], "16", "ModelView's matrix stride");
    assert_eq!(initial["shininess"][2], "192");
    assert_eq!(initial["shininess"][1], "float");

    // The preview drew the sphere, and moving the diffuse colour redrew it differently.
    assert!(
        out["lit"].as_u64().unwrap_or(0) > 2000,
        "lit pixels: {}",
        out["lit"]
    );
    assert_eq!(
        out["has_picker"], true,
        "a colour picker for DiffuseProduct"
    );
    assert_eq!(out["has_slider"], true, "a slider for Shininess");
    assert_eq!(out["redrawn"], true);
    let changed = out["control_changed_pixels"].as_u64().unwrap_or(0);
    assert!(changed > 1000, "only {changed} pixels changed");

    assert_eq!(
        out["rust_module"], true,
        "the Rust panel shows the generated module"
    );
    assert_eq!(
        out["wgsl_panel"], true,
        "the WGSL panel shows the vertex entry point"
    );

    // The lints' fixes are offered; W1006's (gl_FragColor) applied compiles without it.
    assert!(
        out["fixes"].as_array().is_some_and(|f| f.len() >= 3),
        "{}",
        out["fixes"]
    );
    assert_eq!(out["w1006_before"], 1);
    assert_eq!(out["w1006_after"], 0, "{}", out["fixed_fragment"]);
    assert_eq!(out["fixed_compile"], "ok");
    assert!(!out["fixed_fragment"]
        .as_str()
        .unwrap_or("gl_FragColor")
        .contains("gl_FragColor"));

    // The typo: an error at lecture.frag line 8, in the list and in the gutter.
    let typo = &out["typo"];
    assert_eq!(typo["compile"], "error");
    let first = typo["errors"][0].as_str().unwrap_or("");
    assert!(first.starts_with("lecture.frag:8:"), "{}", typo["errors"]);
    assert!(
        typo["messages"][0].as_str().unwrap_or("").contains("colr"),
        "{}",
        typo["messages"]
    );
    assert_eq!(typo["gutter_errors"], serde_json::json!([8]));

    // The include of another tab.
    let include = &out["include"];
    assert_eq!(include["compile"], "ok", "{}", include["status"]);
    assert!(include["tabs"]
        .as_array()
        .is_some_and(|t| t.iter().any(|n| n == "tint.glsl")));
    assert!(
        offset(&out["include_layout"], "TintColor").is_some(),
        "{}",
        out["include_layout"]
    );
    // `#pragma parameter Gain "gain" 2.0 0.0 4.0 0.5` in the included tab: the slider's range.
    let gain = &out["gain"];
    assert_eq!(
        (&gain["min"], &gain["max"], &gain["step"], &gain["value"]),
        (
            &Value::from("0"),
            &Value::from("4"),
            &Value::from("0.5"),
            &Value::from("2")
        ),
        "{gain}"
    );
    assert!(
        gain["label"]
            .as_str()
            .is_some_and(|l| l.starts_with("gain (Gain)")),
        "{gain}"
    );

    eprintln!(
        "playground: compile {} ms (wasm call, median of {}; min {}, p10 {}, p90 {}), compile and panels {} ms, edit to frame {} ms without the debounce (read back; WebGL link {} ms), {} ms typed (150 ms debounce included, no read back), Rust {} ms",
        out["compile_ms"]["median"], out["compile_ms"]["runs"], out["compile_ms"]["min"], out["compile_ms"]["p10"], out["compile_ms"]["p90"], out["compile_now_ms"], out["edit_to_frame_ms"]["median"], out["link_ms"], out["typed_edit_to_frame_ms"], out["rust_ms"]
    );

    // The share link opens the same program.
    let share = out["share"].as_str().expect("a share link");
    let hash = share
        .find("#p=")
        .map(|at| &share[at..])
        .expect("the program in the fragment");
    let shared = run_page("selftest=load", hash);
    the_lecture(&shared);
    assert_eq!(shared["initial"]["compile"], "ok");
    assert_eq!(offset(&shared["layout"], "Shininess"), Some(192));
}

/// `?vert=URL&frag=URL` opens those files (relative URLs, same origin).
fn vert_and_frag_links_open_those_files() {
    let out = run_page(
        "selftest=load&vert=shaders/lecture.vert&frag=shaders/lecture.frag",
        "",
    );
    the_lecture(&out);
    assert_eq!(
        out["initial"]["compile"], "ok",
        "{}",
        out["initial"]["status"]
    );
    assert_eq!(offset(&out["layout"], "ModelView"), Some(48));
    // A file that is not there: said, and the lecture instead.
    let missing = run_page(
        "selftest=load&vert=shaders/nothing.vert&frag=shaders/lecture.frag",
        "",
    );
    the_lecture(&missing);
    let status = missing["initial"]["status"].as_str().unwrap_or("");
    assert!(
        status.contains("cannot open") && status.contains("nothing.vert: 404"),
        "{status}"
    );
}

/// The preview's frame of the lecture equals wgpu's frame of the same mesh and uniform bytes
/// (glint's WGSL/SPIR-V through glint-runtime), within the tolerance of
/// crates/glint-runtime/tests/webgl2.rs: over the pixels covered in both, the mean of each
/// pixel's largest channel difference under 0.5/255, at most 1 % over 2/255, none over
/// 8/255; at most 1 % of the frame covered in one only.
fn the_preview_draws_what_wgpu_draws() {
    let out = run_page("selftest=frame", "");
    let f = &out["frame"];
    let floats = |v: &Value| -> Vec<f32> {
        v.as_array()
            .expect("numbers")
            .iter()
            .map(|x| x.as_f64().expect("a number") as f32)
            .collect()
    };
    let size = f["size"].as_u64().expect("a size") as u32;
    let (pos, nrm) = (floats(&f["pos"]), floats(&f["nrm"]));
    let indices: Vec<u32> = floats(&f["idx"]).into_iter().map(|i| i as u32).collect();
    let block: Vec<u8> = floats(&f["block"]).into_iter().map(|b| b as u8).collect();
    let webgl: Vec<u8> = floats(&f["pixels"]).into_iter().map(|b| b as u8).collect();
    assert_eq!(webgl.len(), (size * size * 4) as usize);
    let vertices: Vec<shaders::lecture::Vertex> = pos
        .chunks(3)
        .zip(nrm.chunks(3))
        .map(|(p, n)| shaders::lecture::Vertex {
            v_position: [p[0], p[1], p[2], 1.0],
            v_normal: [n[0], n[1], n[2]],
        })
        .collect();
    let n = std::mem::size_of::<shaders::lecture::Uniforms>();
    let uniforms: shaders::lecture::Uniforms = bytemuck::pod_read_unaligned(&block[..n]);

    let gpu = glint_runtime::Gpu::new(wgpu::Backends::VULKAN | wgpu::Backends::GL)
        .expect("the harness found an adapter");
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let desc = glint_runtime::program!(shaders::lecture, Uniforms);
    let pipeline = glint_runtime::Pipeline::new(&gpu, &desc, format).expect("a pipeline");
    let binding = pipeline.bind(&gpu, &uniforms);
    let mesh = glint_runtime::Mesh::new(&gpu, &vertices, &indices);
    let draw = glint_runtime::Draw {
        pipeline: &pipeline,
        mesh: &mesh,
        binding: &binding,
    };
    let frame =
        glint_runtime::render(&gpu, &[draw], format, size, size, [0.0; 4]).expect("a wgpu frame");

    // GL's rows start at the bottom, wgpu's at the top.
    let rows: Vec<u8> = webgl
        .chunks_exact((size * 4) as usize)
        .rev()
        .flatten()
        .copied()
        .collect();
    let summary = glint_testkit::assert_frames_match(&frame.pixels, &rows);
    eprintln!("playground preview against wgpu: {summary}");
}

/// Each 2D sampler has a file input named after it and a checkerboard button: an image made
/// in the page and chosen there is what the preview then samples (and only for its sampler),
/// a recompile keeps it, the button brings the checkerboard back, a file that is no image is
/// said and changes nothing.
fn an_uploaded_image_is_what_its_sampler_draws() {
    let out = run_page(&format!("selftest=texture&{TEXTURED}"), "");
    assert_eq!(
        out["initial"]["compile"], "ok",
        "{}",
        out["initial"]["status"]
    );
    assert_eq!(out["fieldset_hidden"], false);
    let rows: Vec<(&str, &str, &str, &str)> = out["samplers"]
        .as_array()
        .expect("the sampler rows")
        .iter()
        .map(|r| {
            let s = |k: &str| r[k].as_str().unwrap_or("");
            (s("name"), s("label"), s("accept"), s("image"))
        })
        .collect();
    assert_eq!(
        rows,
        [
            ("baseMap", "baseMap (sampler2D)", "image/*", "checkerboard"),
            (
                "detailMap",
                "detailMap (sampler2D)",
                "image/*",
                "checkerboard"
            ),
        ]
    );
    let count = |at: &str, what: &str| out[at][what].as_u64().unwrap_or(u64::MAX);
    let covered = count("checker", "covered");
    assert!(covered > 2000, "covered pixels: {}", out["checker"]);
    assert_eq!(count("checker", "red"), 0, "{}", out["checker"]);
    // baseMap red: red 255 wherever the sphere is, green still the checkerboard's.
    assert_eq!(out["red_redrawn"], true);
    assert_eq!(out["red_shown"], "red.png");
    assert_eq!(count("red", "covered"), covered, "{}", out["red"]);
    assert_eq!(count("red", "red"), covered, "{}", out["red"]);
    assert_eq!(count("red", "green"), 0, "{}", out["red"]);
    // detailMap green too: yellow everywhere, and still after a recompile.
    assert_eq!(count("both", "yellow"), covered, "{}", out["both"]);
    assert_eq!(
        count("recompiled", "yellow"),
        covered,
        "{}",
        out["recompiled"]
    );
    assert_eq!(out["kept_file"], 1, "the file input keeps its file");
    // baseMap's checkerboard again: green stays, red is gone.
    assert_eq!(out["reset_redrawn"], true);
    assert_eq!(out["reset_shown"], "checkerboard");
    assert_eq!(
        count("reset_base", "green"),
        covered,
        "{}",
        out["reset_base"]
    );
    assert_eq!(count("reset_base", "red"), 0, "{}", out["reset_base"]);
    // Both reset: the first frame's pixels exactly.
    assert_eq!(out["reset_differing"], 0);
    let refused = out["not_image"]["shown"].as_str().unwrap_or("");
    assert!(
        refused.starts_with("notes.txt is no image"),
        "{}",
        out["not_image"]
    );
    assert_eq!(out["not_image"]["image"], "checkerboard");
    // An image is upright on the sphere: its upper half red, its lower black.
    assert_eq!(
        out["halves"],
        serde_json::json!({ "top": 255, "bottom": 0 })
    );
}

/// Every control of the page (tabs, buttons, the editor, sliders, colour pickers, file
/// inputs, the mesh menu, the preview) is in the tab sequence and has an accessible name; a
/// tab list's other tabs are one arrow key away, as the ARIA tabs pattern has it.
fn every_control_is_reachable_with_tab_and_named() {
    let out = run_page(&format!("selftest=keyboard&{TEXTURED}"), "");
    assert_eq!(
        out["initial"]["compile"], "ok",
        "{}",
        out["initial"]["status"]
    );
    assert_eq!(out["positive_tabindex"], serde_json::json!([]));
    let sequence = out["sequence"].as_array().expect("the tab sequence");
    for el in sequence {
        assert_eq!(el["focused"], true, "not focusable: {el}");
        assert_eq!(el["tab_leaves"], true, "keeps the Tab key: {el}");
        assert!(
            el["name"].as_str().is_some_and(|n| !n.is_empty()),
            "no accessible name: {el}"
        );
    }
    let has = |kind: &str, name: &str| {
        sequence
            .iter()
            .any(|el| el["kind"] == kind && el["name"].as_str().is_some_and(|n| n.contains(name)))
    };
    for (kind, name) in [
        ("tab", "textured.vert (vertex)"),
        ("tab", "Uniform layout"),
        ("button", "Share link"),
        ("button", "+ include file"),
        ("textarea", "shader source"),
        ("canvas", "preview"),
        ("select", "mesh"),
        ("range", "orbit"),
        ("range", "light z"),
        ("range", "Gain"),
        ("color", "TintColor (vec4)"),
        ("file", "baseMap (sampler2D)"),
        ("file", "detailMap (sampler2D)"),
        ("button", "baseMap: checkerboard"),
        ("button", "detailMap: checkerboard"),
        ("button", "textured.frag:8:5 warning[W1006]"),
        ("button", "fix: "),
    ] {
        assert!(
            has(kind, name),
            "no {kind} named {name:?} in the tab sequence: {sequence:?}"
        );
    }
    // Outside the sequence only the tabs that are not selected and disabled buttons, each
    // named too.
    for el in out["outside"].as_array().expect("the rest") {
        assert!(
            el["kind"] == "tab" || el["disabled"] == true,
            "out of reach: {el}"
        );
        assert!(
            el["name"].as_str().is_some_and(|n| !n.is_empty()),
            "no accessible name: {el}"
        );
    }
    for (list, tabs) in out["tablists"].as_object().expect("the tab lists") {
        assert_eq!(tabs["reached"], tabs["all"], "the arrow keys in #{list}");
    }
    assert_eq!(
        out["tablists"]["output-tabs"]["all"]
            .as_array()
            .map(Vec::len),
        Some(8)
    );
}

/// At a phone's 390x844 and a laptop's 1280x800 (the page in a frame of that size) nothing is
/// wider than the viewport, and the editor, the diagnostics and the preview are there to see.
fn the_page_fits_a_phone_and_a_laptop() {
    for (width, height) in [(390, 844), (1280, 800)] {
        let out = run_page(
            &format!("selftest=layout&frame={width}x{height}&{TEXTURED}"),
            "",
        );
        let l = &out["layout_check"];
        assert_eq!(out["framed_started"], true, "{l}");
        assert_eq!(l["compile"], "ok", "{l}");
        assert_eq!(
            (&l["inner_width"], &l["inner_height"]),
            (&width.into(), &height.into()),
            "{l}"
        );
        assert!(
            l["scroll_width"].as_u64() <= l["client_width"].as_u64(),
            "{width}x{height}: the page scrolls sideways ({} > {}): {}",
            l["scroll_width"],
            l["client_width"],
            l["overflowing"]
        );
        assert_eq!(
            l["overflowing"],
            serde_json::json!([]),
            "{width}x{height}: {l}"
        );
        for part in ["editor", "code", "diagnostics", "preview"] {
            let w = l[part]["width"].as_f64().unwrap_or(0.0);
            let h = l[part]["height"].as_f64().unwrap_or(0.0);
            assert!(w > 0.0 && h > 0.0, "{width}x{height}: #{part} is {w}x{h}");
        }
        assert_eq!(l["samplers"].as_array().map(Vec::len), Some(2), "{l}");
    }
}

glint_testkit::harness! {
    #[needs(glint_testkit::tool("chromium"), glint_testkit::tool("wasm-bindgen"), glint_testkit::GPU)] the_preview_draws_what_wgpu_draws,
    #[needs(glint_testkit::tool("chromium"), glint_testkit::tool("wasm-bindgen"))] the_lecture_compiles_draws_reports_errors_and_shares,
    #[needs(glint_testkit::tool("chromium"), glint_testkit::tool("wasm-bindgen"))] vert_and_frag_links_open_those_files,
    #[needs(glint_testkit::tool("chromium"), glint_testkit::tool("wasm-bindgen"))] an_uploaded_image_is_what_its_sampler_draws,
    #[needs(glint_testkit::tool("chromium"), glint_testkit::tool("wasm-bindgen"))] every_control_is_reachable_with_tab_and_named,
    #[needs(glint_testkit::tool("chromium"), glint_testkit::tool("wasm-bindgen"))] the_page_fits_a_phone_and_a_laptop,
}
