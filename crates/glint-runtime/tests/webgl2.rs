//! The lecture's program as GLSL ES 3.00 (glint's `glsl-es300` target, the shader crate's
//! `VERTEX_GLSL_ES300` and `FRAGMENT_GLSL_ES300`) drawn by WebGL2 in headless Chromium (its
//! SwiftShader renderer), on a page this test serves, and compared with the frame wgpu draws
//! of the same mesh and uniforms from glint's SPIR-V/WGSL.
//!
//! The uniform block gets the very bytes the wgpu binding gets (std140, padded to the GLSL
//! block's 208 bytes), the vertex buffer the same vertices through the locations glint chose.
//! Tolerance: both frames are 8 bits a channel. Over the pixels covered in both, the mean of
//! each pixel's largest channel difference must stay under 0.5/255, at most 1% of them may
//! differ by more than 2/255 and none by more than 8/255 (two rasterizers interpolating, and
//! two compilers evaluating the same f32 arithmetic, `pow(x, 100)` in the specular term
//! amplifying their last bits); at most 1% of the frame may differ in coverage (an edge
//! crossing a pixel centre). Measured on lavapipe against SwiftShader (Chromium 156): 1145
//! pixels covered in both, 4 in one, differences [859, 271, 11, 2, 1, 1] for 0..=5/255.

#![allow(clippy::print_stderr)] // the measured difference is printed for the record

mod support;

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpListener;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use glint_runtime::{render, Draw};
use shaders::lecture as prog;
use support::lecture_frames::{setup, uniforms, vertices};

const SIZE: u32 = 64;
const N_LAT: u32 = 16;

fn numbers<T: std::fmt::Display>(xs: impl IntoIterator<Item = T>) -> String {
    xs.into_iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(",")
}

/// The page: the program's two stages, its vertices and indices, the uniform block's bytes;
/// it draws once and writes the pixels (RGBA8, top row first) into `body[data-pixels]`.
fn page(uniforms: &[u8], block: &str) -> String {
    let mesh = glint_runtime::mesh::uv_sphere(N_LAT, 2 * N_LAT);
    let verts = vertices(&mesh);
    let floats: &[f32] = bytemuck::cast_slice(&verts);
    let stride = prog::VERTEX_BUFFER_LAYOUT.array_stride;
    let attributes = numbers(prog::VERTEX_BUFFER_LAYOUT.attributes.iter().map(|a| {
        format!(
            "[{},{},{}]",
            a.shader_location,
            a.offset,
            a.format.size() / 4
        )
    }));
    format!(
        r#"<!doctype html><html><body><canvas id="c" width="{SIZE}" height="{SIZE}"></canvas><script>
const vs = {vs:?};
const fs = {fs:?};
const vertices = new Float32Array([{floats}]);
const indices = new Uint32Array([{indices}]);
const uniforms = new Uint8Array([{uniforms}]);
const attributes = [{attributes}];
function run() {{
  const gl = document.getElementById('c').getContext('webgl2', {{ antialias: false, preserveDrawingBuffer: true }});
  if (!gl) return 'error: no WebGL2 context';
  const shader = (type, text) => {{
    const s = gl.createShader(type); gl.shaderSource(s, text); gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
    return s;
  }};
  const p = gl.createProgram();
  gl.attachShader(p, shader(gl.VERTEX_SHADER, vs));
  gl.attachShader(p, shader(gl.FRAGMENT_SHADER, fs));
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) return 'error: link: ' + gl.getProgramInfoLog(p);
  gl.useProgram(p);
  const block = gl.getUniformBlockIndex(p, {block:?});
  if (block === gl.INVALID_INDEX) return 'error: no uniform block ' + {block:?};
  const size = gl.getActiveUniformBlockParameter(p, block, gl.UNIFORM_BLOCK_DATA_SIZE);
  if (size !== uniforms.length) return 'error: block size ' + size + ', the page has ' + uniforms.length;
  gl.uniformBlockBinding(p, block, 0);
  const ubo = gl.createBuffer();
  gl.bindBuffer(gl.UNIFORM_BUFFER, ubo);
  gl.bufferData(gl.UNIFORM_BUFFER, uniforms, gl.STATIC_DRAW);
  gl.bindBufferBase(gl.UNIFORM_BUFFER, 0, ubo);
  const vao = gl.createVertexArray(); gl.bindVertexArray(vao);
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, vertices, gl.STATIC_DRAW);
  for (const [loc, offset, n] of attributes) {{
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, n, gl.FLOAT, false, {stride}, offset);
  }}
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
  gl.viewport(0, 0, {SIZE}, {SIZE});
  gl.enable(gl.DEPTH_TEST); gl.depthFunc(gl.LESS);
  gl.clearColor(0, 0, 0, 0); gl.clearDepth(1); gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.drawElements(gl.TRIANGLES, indices.length, gl.UNSIGNED_INT, 0);
  const px = new Uint8Array({SIZE} * {SIZE} * 4);
  gl.readPixels(0, 0, {SIZE}, {SIZE}, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const err = gl.getError();
  if (err !== gl.NO_ERROR) return 'error: GL error ' + err;
  // GL's rows start at the bottom; wgpu's at the top.
  const rows = [];
  for (let y = {SIZE} - 1; y >= 0; y--) rows.push(Array.from(px.subarray(y * {SIZE} * 4, (y + 1) * {SIZE} * 4)).join(','));
  return rows.join(',');
}}
let result;
try {{ result = run(); }} catch (e) {{ result = 'error: ' + e.message; }}
document.body.setAttribute('data-pixels', result);
</script></body></html>"#,
        vs = prog::VERTEX_GLSL_ES300,
        fs = prog::FRAGMENT_GLSL_ES300,
        indices = numbers(&mesh.indices),
        uniforms = numbers(uniforms),
        floats = numbers(floats),
    )
}

/// Serves `page` to every GET on a local port until the returned guard's thread ends.
fn serve(page: String) -> (u16, std::thread::JoinHandle<()>) {
    let listener = TcpListener::bind("127.0.0.1:0").expect("a local port");
    let port = listener.local_addr().expect("an address").port();
    listener.set_nonblocking(true).expect("nonblocking");
    let handle = std::thread::spawn(move || {
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(90) {
            match listener.accept() {
                Ok((stream, _)) => {
                    stream.set_nonblocking(false).expect("blocking");
                    let mut reader = BufReader::new(&stream);
                    let mut line = String::new();
                    if reader.read_line(&mut line).is_err() {
                        continue;
                    }
                    // Headers up to the blank line.
                    loop {
                        let mut h = String::new();
                        if reader.read_line(&mut h).map_or(true, |n| n == 0) || h == "\r\n" {
                            break;
                        }
                    }
                    let (status, body) = if line.starts_with("GET / ") {
                        ("200 OK", page.as_str())
                    } else {
                        ("404 Not Found", "")
                    };
                    let mut out = &stream;
                    let _ = write!(
                        out,
                        "HTTP/1.1 {status}\r\nContent-Type: text/html\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
                        body.len()
                    );
                }
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {
                    std::thread::sleep(Duration::from_millis(10));
                }
                Err(_) => break,
            }
        }
    });
    (port, handle)
}

fn the_lecture_as_glsl_es_300_draws_in_webgl2_as_in_wgpu() {
    let gpu = support::gpu();
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let (pipeline, mesh, binding) = setup(&gpu, false, N_LAT, format, SIZE, SIZE);
    let draw = Draw {
        pipeline: &pipeline,
        mesh: &mesh,
        binding: &binding,
    };
    let frame = render(&gpu, &[draw], format, SIZE, SIZE, [0.0; 4]).expect("a wgpu frame");

    // The same uniforms as the binding, padded to the GLSL block's size.
    let mut uniforms = bytemuck::bytes_of(&uniforms(SIZE, SIZE)).to_vec();
    let block_line = prog::VERTEX_GLSL_ES300
        .lines()
        .find(|l| l.starts_with("layout(std140) uniform "))
        .expect("the uniform block");
    let block = block_line["layout(std140) uniform ".len()..]
        .split_whitespace()
        .next()
        .expect("its name");
    uniforms.resize(uniforms.len().next_multiple_of(16).max(208), 0);

    let (port, server) = serve(page(&uniforms, block));
    let chromium = glint_testkit::tool_path("chromium").expect("the harness found chromium");
    let profile = std::env::temp_dir().join(format!("glint-webgl2-{}", std::process::id()));
    let mut child = Command::new(chromium)
        .args([
            "--headless=new",
            "--no-sandbox",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--disable-gpu-sandbox",
            "--no-first-run",
            "--disable-extensions",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(format!("http://127.0.0.1:{port}/"))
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
    drop(server);

    let attr = dom
        .split("data-pixels=\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .unwrap_or_else(|| panic!("no result in the page:\n{}", &dom[..dom.len().min(2000)]));
    assert!(!attr.starts_with("error"), "WebGL2: {attr}");
    let webgl: Vec<u8> = attr
        .split(',')
        .map(|n| n.parse().expect("a byte"))
        .collect();
    assert_eq!(webgl.len(), (SIZE * SIZE * 4) as usize);

    let summary = glint_testkit::assert_frames_match(&frame.pixels, &webgl);
    eprintln!("webgl2: {summary}");
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU, glint_testkit::tool("chromium"))] the_lecture_as_glsl_es_300_draws_in_webgl2_as_in_wgpu,
}
