//! `glint lsp` driven by a real client: Neovim's built-in LSP client, headless, with a small
//! Lua script that starts `glint lsp`, opens copies of the lecture's shaders, waits for the
//! diagnostics, asks for a hover, applies a code action and waits for its warning to go, then
//! writes what it saw to a JSON file this test reads.

mod common;

use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{root, tool};

const SCRIPT: &str = r#"
local result = {}
local ok, err = pcall(function()
  local client = vim.lsp.start_client({ cmd = { GLINT, 'lsp' }, root_dir = ROOT, name = 'glint' })
  vim.cmd('edit ' .. ROOT .. '/lecture.frag')
  local frag = vim.api.nvim_get_current_buf()
  vim.lsp.buf_attach_client(frag, client)
  vim.wait(30000, function() return #vim.diagnostic.get(frag) > 0 end, 20)
  result.diagnostics = {}
  for _, d in ipairs(vim.diagnostic.get(frag)) do
    local code = d.user_data and d.user_data.lsp and d.user_data.lsp.code or d.code
    table.insert(result.diagnostics, { lnum = d.lnum, col = d.col, message = d.message, code = code })
  end

  vim.cmd('edit ' .. ROOT .. '/lecture.vert')
  local vert = vim.api.nvim_get_current_buf()
  vim.lsp.buf_attach_client(vert, client)
  local line, col
  for i, l in ipairs(vim.api.nvim_buf_get_lines(vert, 0, -1, false)) do
    local c = l:find('ModelView%*vec4')
    if c then line, col = i - 1, c end
  end
  local hover = vim.lsp.buf_request_sync(vert, 'textDocument/hover',
    { textDocument = { uri = vim.uri_from_bufnr(vert) }, position = { line = line, character = col } }, 20000)
  result.hover = hover[client].result.contents.value

  local d = vim.diagnostic.get(frag)[1]
  local at = { line = d.lnum, character = d.col }
  local actions = vim.lsp.buf_request_sync(frag, 'textDocument/codeAction',
    { textDocument = { uri = vim.uri_from_bufnr(frag) }, range = { start = at, ['end'] = at },
      context = { diagnostics = {} } }, 20000)
  local action = actions[client].result[1]
  result.action = action.title
  vim.lsp.util.apply_workspace_edit(action.edit, 'utf-16')
  result.fixed = table.concat(vim.api.nvim_buf_get_lines(frag, 0, -1, false), '\n')
  vim.wait(30000, function() return #vim.diagnostic.get(frag) == 0 end, 20)
  result.after = #vim.diagnostic.get(frag)
end)
result.ok = ok
result.err = err and tostring(err)
vim.fn.writefile({ vim.fn.json_encode(result) }, OUT)
vim.cmd('qa!')
"#;

fn lua_string(s: &str) -> String {
    format!("'{}'", s.replace('\\', "\\\\").replace('\'', "\\'"))
}

fn neovim_gets_diagnostics_hover_and_a_fix() {
    let dir = std::env::temp_dir().join(format!("glint-nvim-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch");
    let dir = dir.canonicalize().expect("canonical");
    for f in ["lecture.vert", "lecture.frag"] {
        std::fs::copy(root().join("shaders/glsl").join(f), dir.join(f)).expect("copy");
    }
    let out = dir.join("result.json");
    let script = dir.join("test.lua");
    let glint = PathBuf::from(env!("CARGO_BIN_EXE_glint"));
    std::fs::write(
        &script,
        format!(
            "GLINT = {}\nROOT = {}\nOUT = {}\n{SCRIPT}",
            lua_string(&glint.display().to_string()),
            lua_string(&dir.display().to_string()),
            lua_string(&out.display().to_string())
        ),
    )
    .expect("script");
    let args = [
        "--headless".to_string(),
        "--clean".into(),
        "-n".into(),
        "-i".into(),
        "NONE".into(),
        "-c".into(),
        format!("luafile {}", script.display()),
    ];
    let r = run_nvim(&dir, &args, &out);
    assert_eq!(r["ok"], serde_json::json!(true), "{r}");
    // The fragment stage's one warning, where glint check puts it (lecture.frag:8:5).
    let d = &r["diagnostics"];
    assert_eq!(d.as_array().map(Vec::len), Some(1), "{r}");
    assert_eq!(
        (d[0]["lnum"].as_u64(), d[0]["col"].as_u64()),
        (Some(7), Some(4)),
        "{r}"
    );
    assert_eq!(d[0]["code"], serde_json::json!("W1006"), "{r}");
    let hover = r["hover"].as_str().unwrap_or_default();
    assert!(hover.contains("offset 48, size 64"), "{hover}");
    assert!(
        hover.contains("lecture::Uniforms::model_view: glam::Mat4"),
        "{hover}"
    );
    assert!(
        r["action"].as_str().is_some_and(|a| a.contains("W1006")),
        "{r}"
    );
    let fixed = r["fixed"].as_str().unwrap_or_default();
    assert!(
        fixed.contains("out vec4 fragColor;") && !fixed.contains("gl_FragColor"),
        "{fixed}"
    );
    assert_eq!(r["after"], serde_json::json!(0), "{r}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// What a check script wrote, running `nvim` headless with `args` in `dir` until it quits.
fn run_nvim(dir: &std::path::Path, args: &[String], out: &std::path::Path) -> serde_json::Value {
    let nvim = tool("nvim");
    let glint = PathBuf::from(env!("CARGO_BIN_EXE_glint"));
    // `glint` on PATH, as the documentation asks.
    let path = std::env::join_paths(
        std::iter::once(glint.parent().expect("a folder").to_path_buf()).chain(
            std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default()),
        ),
    )
    .expect("a PATH");
    let mut child = Command::new(nvim)
        .args(args)
        .current_dir(dir)
        .env("PATH", path)
        .env("XDG_STATE_HOME", dir)
        .env("XDG_DATA_HOME", dir)
        .env("XDG_CONFIG_HOME", dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("nvim starts");
    let start = Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            panic!("nvim did not finish in two minutes");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let text = std::fs::read_to_string(out).expect("nvim wrote its result");
    serde_json::from_str(&text).expect("JSON")
}

/// docs/editors.md's Neovim block, as written, is the `init.lua` of a headless Neovim that
/// opens the lecture's fragment shader: the file becomes `glsl`, the server starts and its
/// diagnostic arrives.
fn the_documented_neovim_setup_starts_the_server() {
    let docs = std::fs::read_to_string(root().join("docs/editors.md")).expect("docs");
    let marker = "<!-- tests/editor.rs runs this block as written -->\n```lua\n";
    let start = docs.find(marker).expect("the marked block") + marker.len();
    let block = &docs[start..start + docs[start..].find("```").expect("its end")];
    let dir = std::env::temp_dir().join(format!("glint-nvim-doc-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch");
    let dir = dir.canonicalize().expect("canonical");
    for f in ["lecture.vert", "lecture.frag"] {
        std::fs::copy(root().join("shaders/glsl").join(f), dir.join(f)).expect("copy");
    }
    std::fs::write(dir.join("init.lua"), block).expect("init.lua");
    let out = dir.join("result.json");
    std::fs::write(
        dir.join("check.lua"),
        format!(
            r#"local buf = vim.api.nvim_get_current_buf()
vim.wait(30000, function() return #vim.diagnostic.get(buf) > 0 end, 20)
local codes = {{}}
for _, d in ipairs(vim.diagnostic.get(buf)) do
  local code = d.user_data and d.user_data.lsp and d.user_data.lsp.code or d.code
  table.insert(codes, code)
end
vim.fn.writefile({{ vim.fn.json_encode({{ filetype = vim.bo[buf].filetype, codes = codes, clients = #vim.lsp.buf_get_clients(buf) }}) }}, {})
vim.cmd('qa!')
"#,
            lua_string(&out.display().to_string())
        ),
    )
    .expect("check.lua");
    let args: Vec<String> = [
        "--headless",
        "-u",
        "init.lua",
        "-n",
        "-i",
        "NONE",
        "lecture.frag",
        "-c",
        "luafile check.lua",
    ]
    .map(String::from)
    .to_vec();
    let r = run_nvim(&dir, &args, &out);
    assert_eq!(r["filetype"], serde_json::json!("glsl"), "{r}");
    assert_eq!(r["clients"], serde_json::json!(1), "{r}");
    assert_eq!(r["codes"], serde_json::json!(["W1006"]), "{r}");
    let _ = std::fs::remove_dir_all(&dir);
}

glint_testkit::harness! {
    #[needs(glint_testkit::tool("nvim"))] neovim_gets_diagnostics_hover_and_a_fix,
    #[needs(glint_testkit::tool("nvim"))] the_documented_neovim_setup_starts_the_server,
}
