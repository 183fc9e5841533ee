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
  if (scenario === 'texture') return texture();
  if (scenario === 'keyboard') return keyboard();
  if (scenario === 'layout') return await layout();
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

// ---- samplers: an image made in the page, chosen as a user would choose a file ----

// A 64x64 PNG of `css`, its lower half of `lower` where given (down to a 2x2 mipmap level,
// the halves stay apart).
async function imageFile(name, css, lower = css) {
  const c = document.createElement('canvas');
  c.width = 64; c.height = 64;
  const g = c.getContext('2d');
  g.fillStyle = css;
  g.fillRect(0, 0, 64, 32);
  g.fillStyle = lower;
  g.fillRect(0, 32, 64, 32);
  const blob = await new Promise((r) => c.toBlob(r, 'image/png'));
  return new File([blob], name, { type: 'image/png' });
}

async function choose(sampler, file) {
  const input = $(`#samplers input[type=file][data-sampler="${sampler}"]`);
  const dt = new DataTransfer();
  dt.items.add(file);
  input.files = dt.files;
  input.dispatchEvent(new Event('change', { bubbles: true }));
  const row = input.closest('.sampler');
  const shows = row.querySelector('.image');
  await until(`${sampler} drawing ${file.name}`, () => row.dataset.image === file.name || shows.classList.contains('error'));
  if (row.dataset.image !== file.name) throw new Error(`${sampler}: ${shows.textContent}`);
}

// How the covered pixels (those not of the background, the corner's colour) look: how many,
// and how many have red 255, green 255, both.
function coverage(px) {
  const bg = px.slice(0, 3);
  const c = { covered: 0, red: 0, green: 0, yellow: 0 };
  for (let i = 0; i < px.length; i += 4) {
    if (px[i] === bg[0] && px[i + 1] === bg[1] && px[i + 2] === bg[2]) continue;
    c.covered++;
    if (px[i] === 255) c.red++;
    if (px[i + 1] === 255) c.green++;
    if (px[i] === 255 && px[i + 1] === 255 && px[i + 2] === 0) c.yellow++;
  }
  return c;
}

// The test's program: red from baseMap, green from detailMap, plus Gain * TintColor (Gain is
// set to 0 here, so the samplers alone give the colour).
async function texture() {
  const pg = window.playground;
  out.samplers = [...document.querySelectorAll('#samplers .sampler')].map((row) => ({ name: row.dataset.sampler, label: row.querySelector('label').textContent, accept: row.querySelector('input').accept, image: row.dataset.image }));
  out.fieldset_hidden = $('#samplers').closest('fieldset').hidden;
  const gain = $('input[data-uniform="Gain:float"]');
  gain.value = '0';
  gain.dispatchEvent(new Event('input', { bubbles: true }));
  const checker = pixels();
  out.checker = coverage(checker);
  let frames = pg.stats.frames;
  await choose('baseMap', await imageFile('red.png', '#ff0000'));
  out.red_redrawn = pg.stats.frames > frames;
  out.red = coverage(pixels());
  out.red_shown = $('#samplers [data-sampler="baseMap"] .image').textContent;
  await choose('detailMap', await imageFile('green.png', '#00ff00'));
  out.both = coverage(pixels());
  // A recompile keeps the chosen images.
  pg.compileNow();
  out.recompiled = coverage(pixels());
  out.kept_file = $('#sampler-baseMap').files.length;
  frames = pg.stats.frames;
  $('#samplers [data-sampler-reset="baseMap"]').click();
  out.reset_redrawn = pg.stats.frames > frames;
  out.reset_base = coverage(pixels());
  out.reset_shown = $('#samplers [data-sampler="baseMap"]').dataset.image;
  $('#samplers [data-sampler-reset="detailMap"]').click();
  out.reset_differing = differing(checker, pixels());
  // Something that is no image: said, and the checkerboard stays.
  const input = $('#sampler-baseMap');
  const dt = new DataTransfer();
  dt.items.add(new File(['not an image'], 'notes.txt', { type: 'text/plain' }));
  input.files = dt.files;
  input.dispatchEvent(new Event('change', { bubbles: true }));
  const shows = $('#samplers [data-sampler="baseMap"] .image');
  await until('the refusal of notes.txt', () => shows.classList.contains('error'));
  out.not_image = { shown: shows.textContent, image: input.closest('.sampler').dataset.image };
  // Upright: the image's top on the sphere's upper half. The middle column of the frame,
  // from its top (the last row: GL's rows start at the bottom) to its bottom, a quarter of the
  // way in from either end (at the pole a minified level mixes both halves).
  await choose('baseMap', await imageFile('halves.png', '#ff0000', '#000000'));
  const px = pixels(), w = pg.preview.canvas.width, h = pg.preview.canvas.height;
  const bg = px.slice(0, 3);
  const column = [];
  for (let y = h - 1; y >= 0; y--) {
    const i = (y * w + w / 2) * 4;
    if (px[i] !== bg[0] || px[i + 1] !== bg[1] || px[i + 2] !== bg[2]) column.push(px[i]);
  }
  out.halves = { top: column[Math.floor(column.length / 4)], bottom: column[Math.floor(column.length * 3 / 4)] };
}

// ---- the keyboard: every control in the tab sequence, each with a name ----

// The accessible name, as far as this page needs the computation: aria-labelledby,
// aria-label, a <label>, a button's text, the title.
function accessibleName(el) {
  const by = el.getAttribute('aria-labelledby');
  if (by) return by.split(/\s+/).map((id) => document.getElementById(id)?.textContent || '').join(' ').trim();
  const aria = (el.getAttribute('aria-label') || '').trim();
  if (aria) return aria;
  // A label's text without that of the controls inside it (a <select>'s options).
  const own = (label) => {
    const c = label.cloneNode(true);
    c.querySelectorAll('select, input, textarea, button').forEach((e) => e.remove());
    return c.textContent;
  };
  const squeeze = (t) => t.replace(/\s+/g, ' ').trim();
  const labels = squeeze([...(el.labels || [])].map(own).join(' '));
  if (labels) return labels;
  if (el.tagName === 'BUTTON') { const t = squeeze(el.textContent); if (t) return t; }
  return squeeze(el.title || '');
}

function kind(el) {
  if (el.getAttribute('role') === 'tab') return 'tab';
  if (el.tagName === 'INPUT') return el.type;
  return el.tagName.toLowerCase();
}

const shownOnPage = (el) => !el.closest('[hidden]') && el.getClientRects().length > 0;

async function keyboard() {
  const interactive = [...document.querySelectorAll('a[href], button, input, select, textarea, [tabindex], [role=tab]')]
    .filter(shownOnPage);
  out.positive_tabindex = interactive.filter((el) => el.tabIndex > 0).map((el) => el.outerHTML.slice(0, 80));
  // Tab visits the elements of tabindex 0 in the document's order (none has a positive one);
  // a tab list's other tabs are reached with the arrow keys from its selected tab.
  const sequence = interactive.filter((el) => el.tabIndex >= 0 && !el.disabled);
  out.sequence = sequence.map((el) => {
    el.focus();
    const focused = document.activeElement === el;
    // Nothing keeps the focus: a Tab key press reaches the browser.
    const tab = el.dispatchEvent(new KeyboardEvent('keydown', { key: 'Tab', bubbles: true, cancelable: true }));
    return { kind: kind(el), name: accessibleName(el), focused, tab_leaves: tab, id: el.id || el.dataset.file || el.dataset.output || el.dataset.uniform || el.dataset.sampler || el.dataset.samplerReset || '' };
  });
  out.outside = interactive.filter((el) => !sequence.includes(el))
    .map((el) => ({ kind: kind(el), name: accessibleName(el), disabled: !!el.disabled, id: el.id || el.dataset.file || el.dataset.output || '' }));
  out.tablists = {};
  for (const bar of document.querySelectorAll('[role=tablist]')) {
    const count = bar.querySelectorAll('[role=tab]').length;
    bar.querySelector('[aria-selected=true]').focus();
    const reached = [];
    for (let i = 0; i < count; i++) {
      const at = document.activeElement;
      reached.push(at.dataset.file || at.dataset.output);
      at.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight', bubbles: true, cancelable: true }));
    }
    out.tablists[bar.id] = { reached, all: [...bar.querySelectorAll('[role=tab]')].map((t) => t.dataset.file || t.dataset.output) };
  }
}

// ---- the layout in a frame of the size ?frame=WxH gives ----

// The page in an <iframe> of that size (Chromium's headless window is at least 500 pixels
// wide): its media queries and the measures below see the frame's viewport.
async function layout() {
  const [width, height] = q.get('frame').split('x').map(Number);
  const frame = document.createElement('iframe');
  frame.width = width; frame.height = height;
  frame.style.border = '0';
  const program = new URLSearchParams({ vert: q.get('vert'), frag: q.get('frag') });
  frame.src = 'index.html?' + program;
  document.body.append(frame);
  await until('the framed page', () => frame.contentWindow.playground);
  const w = frame.contentWindow, d = w.document;
  out.framed_started = await w.playground.ready;
  await until('the framed page\'s compile', () => w.playground.stats.compiles > 0);
  const root = d.documentElement;
  // The width inside the vertical scroll bar, if the frame draws one.
  const room = root.clientWidth;
  // Elements past the viewport's edges that no scrolling box of theirs holds.
  const clipped = (el) => {
    for (let a = el.parentElement; a && a !== d.body; a = a.parentElement) {
      if (w.getComputedStyle(a).overflowX !== 'visible') return true;
    }
    return false;
  };
  const name = (el) => el.tagName.toLowerCase() + (el.id ? '#' + el.id : '') + (typeof el.className === 'string' && el.className ? '.' + el.className.split(' ').join('.') : '');
  const overflowing = [...d.body.querySelectorAll('*')].filter((el) => {
    const r = el.getBoundingClientRect();
    return r.width > 0 && (r.right > room + 0.5 || r.left < -0.5) && !clipped(el);
  }).map((el) => `${name(el)} ${Math.round(el.getBoundingClientRect().left)}..${Math.round(el.getBoundingClientRect().right)}`);
  const size = (el) => { const r = el.getBoundingClientRect(); return { width: r.width, height: r.height, left: r.left, right: r.right }; };
  out.layout_check = {
    inner_width: w.innerWidth, inner_height: w.innerHeight, client_width: room, scroll_width: root.scrollWidth, overflowing,
    compile: d.body.dataset.compile,
    editor: size(d.getElementById('editor')), code: size(d.getElementById('code')),
    diagnostics: size(d.getElementById('diagnostics')), preview: size(d.getElementById('preview')),
    samplers: [...d.querySelectorAll('#samplers .sampler')].map(size),
  };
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
