// Driven by tests/page.rs: acts on the playground as a user would (typing into the editor,
// moving a control, pressing Share) and writes what the page then shows into
// <pre id="selftest"> as JSON. The page's load is held (an image the test's server answers
// only when this script is done), so that Chromium's --dump-dom waits for it in real time.
import { compile } from './pkg/glint_wasm.js';

const q = new URLSearchParams(location.search);
const hold = new Image();
hold.src = `http://127.0.0.1:${q.get('hold')}/hold`;
document.body.append(hold);

const out = { errors: [] };
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const $ = (sel) => document.querySelector(sel);
const text = (sel) => $(sel)?.textContent ?? null;

async function until(what, f, ms = 20000) {
  const t0 = performance.now();
  while (!f()) {
    if (performance.now() - t0 > ms) throw new Error('timed out waiting for ' + what);
    await sleep(5);
  }
}

// What the page shows now.
function shown() {
  const row = (name) => [...document.querySelectorAll(`#output-panel tr[data-member="${name}"] td`)].map((td) => td.textContent);
  return {
    compile: document.body.dataset.compile,
    status: text('#status'),
    errors: [...document.querySelectorAll('#diagnostics li.error .where')].map((e) => e.textContent),
    messages: [...document.querySelectorAll('#diagnostics li.error')].map((e) => e.textContent),
    gutter_errors: [...document.querySelectorAll('#gutter span.error')].map((e) => +e.dataset.line),
    model_view: row('ModelView'),
    shininess: row('Shininess'),
    tabs: [...document.querySelectorAll('#file-tabs [role=tab]')].map((t) => t.dataset.file),
  };
}

// Pixels of the preview, and how many differ between two such.
function pixels() { return window.playground.preview.pixels(); }
function differing(a, b) {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) n++;
  return n;
}
function lit(px) {
  let n = 0;
  for (let i = 0; i < px.length; i += 4) if (px[i] + px[i + 1] + px[i + 2] > 90) n++;
  return n;
}

// Types `value` into the editor for `file`, as a user's edit arrives (an input event).
async function type(file, value) {
  const pg = window.playground;
  pg.selectFile(file);
  const before = pg.stats.compiles;
  const ta = $('#code');
  ta.value = value;
  ta.dispatchEvent(new Event('input', { bubbles: true }));
  await until('the compile after an edit', () => pg.stats.compiles > before);
}

function median(xs) { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; }

async function main() {
  const pg = window.playground;
  out.started = await pg.ready;
  await until('the first compile', () => pg.stats.compiles > 0);
  const scenario = q.get('selftest');
  const lecture = { ...pg.state.files };
  out.initial = shown();
  out.files = lecture;
  out.vertex = pg.state.vertex;
  out.fragment = pg.state.fragment;
  out.layout = pg.state.result.layout;
  if (scenario === 'frame') {
    // A 64x64 frame on a transparent background, and the mesh and uniform bytes it drew.
    const c = pg.preview.canvas;
    const size = [c.width, c.height];
    c.width = 64; c.height = 64;
    pg.preview.clear = [0, 0, 0, 0];
    pg.redraw();
    const m = pg.preview.last.mesh;
    out.frame = { size: 64, pixels: Array.from(pixels()), block: Array.from(pg.preview.last.blocks[0]), pos: m.pos, nrm: m.nrm, idx: m.idx };
    [c.width, c.height] = size;
  }
  if (scenario !== 'main') return;

  // Moving a control changes the preview.
  const before = pixels();
  out.lit = lit(before);
  const picker = $('input[data-uniform="DiffuseProduct:vec4"]');
  out.has_picker = !!picker;
  const frames = pg.stats.frames;
  picker.value = '#00ff00';
  picker.dispatchEvent(new Event('input', { bubbles: true }));
  out.redrawn = pg.stats.frames > frames;
  out.control_changed_pixels = differing(before, pixels());
  const shine = $('input[data-uniform="Shininess:float"]');
  out.has_slider = !!shine && shine.type === 'range';

  // The compile in the page, many times: the wasm call alone, and what an edit costs up to
  // the new frame without the debounce (compile, panels, controls, draw, read back).
  const files = JSON.stringify(pg.state.files);
  // Warm: V8 compiles the module's hot functions again with its optimizing tier.
  for (let i = 0; i < 50; i++) compile(files, pg.state.vertex, pg.state.fragment);
  const runs = [];
  for (let i = 0; i < 300; i++) {
    const t0 = performance.now();
    compile(files, pg.state.vertex, pg.state.fragment);
    runs.push(performance.now() - t0);
  }
  const pct = (p) => [...runs].sort((a, b) => a - b)[Math.floor(p * (runs.length - 1))];
  out.compile_ms = { median: median(runs), mean: runs.reduce((a, b) => a + b, 0) / runs.length, min: Math.min(...runs), p10: pct(0.1), p90: pct(0.9), runs: runs.length };
  const frame = [], link = [];
  for (let i = 0; i < 30; i++) {
    const t0 = performance.now();
    pg.compileNow();
    pixels();
    frame.push(performance.now() - t0);
    link.push(pg.stats.lastLinkMs);
  }
  out.link_ms = median(link);
  out.edit_to_frame_ms = { median: median(frame), runs: frame.length };
  const noFrame = [];
  for (let i = 0; i < 30; i++) {
    const t0 = performance.now();
    pg.compileNow();
    noFrame.push(performance.now() - t0);
  }
  out.compile_now_ms = median(noFrame);

  // The panels: the Rust (made when its panel opens) and a target's text.
  const t0 = performance.now();
  $('#output-tabs [data-output="rust"]').click();
  out.rust_ms = performance.now() - t0;
  out.rust_module = (text('#output-panel pre') || '').includes('pub mod lecture {');
  $('#output-tabs [data-output="wgsl"]').click();
  out.wgsl_panel = (text('#output-panel') || '').includes('@vertex');
  $('#output-tabs [data-output="layout"]').click();
  // The same through an input event, the debounce included.
  await type(pg.state.vertex, lecture[pg.state.vertex] + '\n');
  await until('the frame after an edit', () => pg.stats.lastEditToFrameMs !== null);
  out.typed_edit_to_frame_ms = pg.stats.lastEditToFrameMs;

  // The lints' fixes: W1006's on gl_FragColor, applied.
  pg.selectFile(pg.state.fragment);
  const warnings = (code) => pg.state.result.diagnostics.filter((d) => d.code === code && d.file === pg.state.fragment).length;
  out.fixes = [...document.querySelectorAll('#diagnostics .fix')].map((b) => b.textContent);
  const w1006 = [...document.querySelectorAll('#diagnostics li')].find((li) => li.textContent.includes('W1006') && li.textContent.includes(pg.state.fragment + ':'));
  out.w1006_before = warnings('W1006');
  w1006?.querySelector('.fix')?.click();
  out.w1006_after = warnings('W1006');
  out.fixed_fragment = pg.state.files[pg.state.fragment];
  out.fixed_compile = document.body.dataset.compile;

  // A typo in the fragment shader: its error at its line, in the list and the gutter.
  await type(pg.state.fragment, lecture[pg.state.fragment].replace('gl_FragColor = color;', 'gl_FragColor = colr;'));
  out.typo = shown();

  // A file of another tab, included.
  pg.setFile('tint.glsl', '#pragma parameter Gain "gain" 2.0 0.0 4.0 0.5\nuniform float Gain;\nuniform vec4 TintColor;\nvec4 tinted(vec4 c) { return c * TintColor * Gain; }\n');
  await type(pg.state.fragment, '#version 150\n#include "tint.glsl"\nin vec4 color;\nvoid main() { gl_FragColor = tinted(color); }\n');
  out.include = shown();
  const gain = $('input[data-uniform="Gain:float"]');
  out.gain = gain && { min: gain.min, max: gain.max, step: gain.step, value: gain.value, label: gain.closest('label').textContent };
  out.include_layout = pg.state.result.layout;

  // Back to the lecture, shared.
  pg.setFile('tint.glsl', '');
  delete pg.state.files['tint.glsl'];
  await type(pg.state.vertex, lecture[pg.state.vertex]);
  await type(pg.state.fragment, lecture[pg.state.fragment]);
  $('#share').click();
  out.share = $('#share-url').value;
}

try {
  await main();
} catch (e) {
  out.errors.push(String(e && e.stack || e));
}
const pre = document.createElement('pre');
pre.id = 'selftest';
pre.textContent = JSON.stringify(out);
document.body.append(pre);
fetch(`http://127.0.0.1:${q.get('hold')}/release`, { mode: 'no-cors' }).catch(() => {});
