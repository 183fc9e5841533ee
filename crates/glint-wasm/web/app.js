// The playground: tabs of files, glint (WebAssembly) compiling them on every edit, the
// diagnostics at their lines, the layout, reflection and every target's text, and the preview.
import init, { compile, rust, version } from './pkg/glint_wasm.js';
import { Preview } from './preview.js';
import { Scene, buildControls, buildSamplers } from './controls.js';

const $ = (id) => document.getElementById(id);
const DEBOUNCE_MS = 150;
const OUTPUTS = [
  ['layout', 'Uniform layout'], ['reflection', 'Reflection JSON'], ['wgsl', 'WGSL'],
  ['glsl-es300', 'GLSL ES 3.00'], ['glsl330', 'GLSL 330'], ['msl', 'MSL'], ['hlsl', 'HLSL'], ['rust', 'Rust'],
];

const state = { files: {}, vertex: '', fragment: '', active: '', result: null, output: 'layout', notice: '' };
const scene = new Scene();
const memory = new Map(); // control values by uniform name and type, across compiles
const preview = new Preview($('preview'));
let valueOf = () => null;
let timer = null;
// What the tests and the benchmark read.
const stats = { compiles: 0, lastCompileMs: 0, lastLinkMs: 0, frames: 0, lastEditToFrameMs: null };
let editStart = null;

// ---- loading: a share link, ?vert=&frag=, or the lecture ----

function encodeProgram() {
  const json = JSON.stringify({ files: state.files, vertex: state.vertex, fragment: state.fragment });
  const bytes = new TextEncoder().encode(json);
  let bin = '';
  bytes.forEach((b) => { bin += String.fromCharCode(b); });
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function decodeProgram(text) {
  const b64 = text.replace(/-/g, '+').replace(/_/g, '/');
  const bin = atob(b64 + '='.repeat((4 - (b64.length % 4)) % 4));
  const p = JSON.parse(new TextDecoder().decode(Uint8Array.from(bin, (c) => c.charCodeAt(0))));
  if (typeof p.files !== 'object' || !(p.vertex in p.files) || !(p.fragment in p.files)) throw new Error('not a program');
  return p;
}

async function fetchText(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: ${r.status} ${r.statusText}`);
  return r.text();
}

const baseName = (url) => decodeURIComponent(new URL(url, location.href).pathname.split('/').pop() || url);

// Fetches the stages and, next to each, what they #include (files the tabs then hold).
async function loadUrls(vert, frag) {
  const files = {};
  const vertex = baseName(vert), fragment = baseName(frag);
  files[vertex] = await fetchText(vert);
  files[fragment] = await fetchText(frag);
  const queue = [[vertex, vert], [fragment, frag]];
  while (queue.length) {
    const [name, url] = queue.shift();
    for (const m of files[name].matchAll(/^\s*#\s*include\s+"([^"]+)"/gm)) {
      if (m[1] in files || Object.keys(files).length > 32) continue;
      const at = new URL(m[1], new URL(url, location.href)).href;
      try { files[m[1]] = await fetchText(at); queue.push([m[1], at]); } catch { /* the compile reports it */ }
    }
  }
  return { files, vertex, fragment };
}

async function loadInitial() {
  const hash = location.hash.startsWith('#p=') ? location.hash.slice(3) : null;
  if (hash) {
    try { return decodeProgram(hash); } catch (e) { state.notice = 'the share link holds no program (' + e.message + '): the lecture instead'; }
  }
  const q = new URLSearchParams(location.search);
  if (q.get('vert') && q.get('frag')) {
    try { return await loadUrls(q.get('vert'), q.get('frag')); } catch (e) { state.notice = 'cannot open ' + e.message + ': the lecture instead'; }
  }
  return loadUrls('shaders/lecture.vert', 'shaders/lecture.frag');
}

// ---- tabs and editor ----

function order() {
  const rest = Object.keys(state.files).filter((n) => n !== state.vertex && n !== state.fragment).sort();
  return [state.vertex, state.fragment, ...rest];
}

function renderTabs() {
  const bar = $('file-tabs');
  bar.replaceChildren();
  const diags = state.result ? state.result.diagnostics : [];
  for (const name of order()) {
    const b = document.createElement('button');
    b.type = 'button';
    b.setAttribute('role', 'tab');
    b.setAttribute('aria-selected', String(name === state.active));
    b.tabIndex = name === state.active ? 0 : -1;
    b.dataset.file = name;
    const role = name === state.vertex ? ' (vertex)' : name === state.fragment ? ' (fragment)' : '';
    b.textContent = name + role;
    if (diags.some((d) => d.file === name && d.severity === 'error')) b.classList.add('has-error');
    else if (diags.some((d) => d.file === name && d.severity === 'warning')) b.classList.add('has-warning');
    b.addEventListener('click', () => selectFile(name));
    bar.append(b);
  }
  $('remove-file').disabled = state.active === state.vertex || state.active === state.fragment;
}

// Arrow keys move between the tabs of a tab list, as the ARIA pattern has it.
function arrowKeys(bar, select) {
  bar.addEventListener('keydown', (e) => {
    if (e.key !== 'ArrowRight' && e.key !== 'ArrowLeft') return;
    const tabs = [...bar.querySelectorAll('[role=tab]')];
    const i = tabs.indexOf(document.activeElement);
    if (i < 0) return;
    const next = tabs[(i + (e.key === 'ArrowRight' ? 1 : tabs.length - 1)) % tabs.length];
    select(next);
    bar.querySelector('[aria-selected=true]')?.focus();
    e.preventDefault();
  });
}

function selectFile(name) {
  state.active = name;
  $('code').value = state.files[name];
  renderTabs();
  renderGutter();
}

function renderGutter() {
  const lines = state.files[state.active].split('\n').length;
  const marks = new Map();
  for (const d of state.result ? state.result.diagnostics : []) {
    if (d.file !== state.active || !d.line) continue;
    const prev = marks.get(d.line);
    if (!prev || d.severity === 'error') marks.set(d.line, { severity: d.severity, message: `${d.code}: ${d.message}` });
  }
  const g = $('gutter');
  g.replaceChildren();
  for (let i = 1; i <= lines; i++) {
    const s = document.createElement('span');
    s.textContent = i + '\n';
    const m = marks.get(i);
    if (m) { s.className = m.severity; s.title = m.message; s.dataset.line = i; }
    g.append(s);
  }
  g.scrollTop = $('code').scrollTop;
}

function goTo(file, line, column) {
  selectFile(file);
  const ta = $('code');
  const lines = ta.value.split('\n');
  let at = 0;
  for (let i = 0; i < line - 1 && i < lines.length; i++) at += lines[i].length + 1;
  at += Math.max(0, (column || 1) - 1);
  ta.focus();
  ta.setSelectionRange(at, at);
  const lh = parseFloat(getComputedStyle(ta).lineHeight) || 19;
  ta.scrollTop = Math.max(0, (line - 4) * lh);
  renderGutter();
}

// ---- compiling ----

function setStatus(kind, text) {
  const s = $('status');
  s.className = kind;
  s.textContent = text;
}

function compileNow() {
  clearTimeout(timer);
  timer = null;
  const t0 = performance.now();
  const result = JSON.parse(compile(JSON.stringify(state.files), state.vertex, state.fragment));
  stats.lastCompileMs = performance.now() - t0;
  stats.compiles++;
  state.result = result;
  const errors = result.diagnostics.filter((d) => d.severity === 'error').length;
  const warnings = result.diagnostics.length - errors;
  setStatus(result.ok ? 'ok' : 'error', result.ok
    ? `compiled in ${stats.lastCompileMs.toFixed(1)} ms${warnings ? `, ${warnings} warning${warnings > 1 ? 's' : ''}` : ''}`
    : `${errors} error${errors > 1 ? 's' : ''}`);
  if (state.notice) { $('status').textContent += ' · ' + state.notice; $('status').classList.add('error'); }
  document.body.dataset.compile = result.ok ? 'ok' : 'error';
  renderTabs();
  renderGutter();
  renderDiagnostics();
  renderOutput();
  if (result.ok) updatePreview();
  return result;
}

function schedule() {
  if (editStart === null) editStart = performance.now();
  clearTimeout(timer);
  timer = setTimeout(compileNow, DEBOUNCE_MS);
}

function renderDiagnostics() {
  const list = $('diagnostics');
  list.replaceChildren();
  const diags = state.result.diagnostics;
  $('diag-count').textContent = diags.length ? `(${diags.length})` : '';
  for (const d of diags) {
    const li = document.createElement('li');
    li.className = d.severity;
    const b = document.createElement('button');
    b.type = 'button';
    const where = document.createElement('span');
    where.className = 'where';
    where.textContent = d.file ? `${d.file}:${d.line}:${d.column}` : 'program';
    const code = document.createElement('span');
    code.className = 'code';
    code.textContent = ` ${d.severity}[${d.code}] `;
    b.append(where, code, document.createTextNode(d.message));
    for (const n of d.notes || []) {
      const note = document.createElement('span');
      note.className = 'notes';
      note.textContent = 'note: ' + n;
      b.append(note);
    }
    if (d.file && d.file in state.files) b.addEventListener('click', () => goTo(d.file, d.line, d.column));
    li.append(b);
    // The language server's fix, as its code action offers it.
    if (d.fix && d.fix.file in state.files) {
      const f = document.createElement('button');
      f.type = 'button';
      f.className = 'fix';
      f.textContent = 'fix: ' + d.fix.title;
      f.addEventListener('click', () => {
        state.files[d.fix.file] = d.fix.text;
        selectFile(d.fix.file);
        compileNow();
      });
      li.append(f);
    }
    list.append(li);
  }
  if (!diags.length) {
    const li = document.createElement('li');
    li.className = 'hint';
    li.textContent = 'no errors, no warnings';
    list.append(li);
  }
}

// ---- outputs ----

function renderOutputTabs() {
  const bar = $('output-tabs');
  bar.replaceChildren();
  for (const [key, label] of OUTPUTS) {
    const b = document.createElement('button');
    b.type = 'button';
    b.setAttribute('role', 'tab');
    b.setAttribute('aria-selected', String(key === state.output));
    b.tabIndex = key === state.output ? 0 : -1;
    b.dataset.output = key;
    b.textContent = label;
    b.addEventListener('click', () => { state.output = key; renderOutputTabs(); renderOutput(); });
    bar.append(b);
  }
}

function pre(text) {
  const p = document.createElement('pre');
  p.textContent = text;
  return p;
}

function layoutTable(result) {
  const wrap = document.createElement('div');
  const blocks = result.reflection ? result.reflection.uniform_blocks : [];
  if (!result.layout.length) { wrap.append(pre(result.ok ? 'The program has no uniform block.' : 'The program did not compile.')); return wrap; }
  const strides = new Map();
  for (const b of blocks) for (const m of b.members) strides.set(b.name + '.' + m.name, m);
  let last = null, tbody = null;
  for (const row of result.layout) {
    if (row.block !== last) {
      last = row.block;
      const block = blocks.find((b) => b.name === row.block);
      const h = document.createElement('h3');
      h.textContent = `${row.block} (binding ${row.binding}${block ? `, ${block.size} bytes` : ''})`;
      const table = document.createElement('table');
      table.id = 'layout-' + row.block;
      table.innerHTML = '<thead><tr><th>name</th><th>type</th><th>offset</th><th>size</th><th>array stride</th><th>matrix stride</th></tr></thead>';
      tbody = document.createElement('tbody');
      table.append(tbody);
      wrap.append(h, table);
    }
    const m = strides.get(row.block + '.' + row.name) || {};
    const tr = document.createElement('tr');
    tr.dataset.member = row.name;
    for (const [v, num] of [[row.name], [row.type], [row.offset, 1], [row.size, 1], [m.array_stride ?? '', 1], [m.matrix_stride ?? '', 1]]) {
      const td = document.createElement('td');
      td.textContent = v;
      if (num) td.className = 'num';
      tr.append(td);
    }
    tbody.append(tr);
  }
  return wrap;
}

function renderOutput() {
  const panel = $('output-panel');
  const r = state.result;
  panel.replaceChildren();
  if (!r) return;
  const key = state.output;
  panel.dataset.output = key;
  if (key === 'layout') panel.append(layoutTable(r));
  else if (key === 'reflection') panel.append(pre(r.reflection ? JSON.stringify(r.reflection, null, 2) : 'The program did not compile.'));
  else if (key === 'rust') {
    // Generated only while this panel is open: it costs more than the compile.
    if (r.ok && r.rust === null && r.rust_error === null) Object.assign(r, JSON.parse(rust()));
    panel.append(pre(r.rust ?? ('No Rust: ' + r.rust_error)));
  }
  else {
    const t = r.targets[key];
    if (!t) { panel.append(pre('The program did not compile.')); return; }
    for (const stage of ['vertex', 'fragment']) {
      const h = document.createElement('h3');
      h.textContent = stage;
      panel.append(h, pre(t[stage] ?? '(none)'));
    }
  }
}

// ---- preview ----

// `#pragma parameter NAME "label" default min max [step]` (RetroArch's convention) in any
// file: the slider of the uniform NAME.
function pragmaParameters() {
  const out = new Map();
  const re = /^[ \t]*#[ \t]*pragma[ \t]+parameter[ \t]+(\w+)[ \t]+"([^"]*)"[ \t]+(\S+)[ \t]+(\S+)[ \t]+(\S+)(?:[ \t]+(\S+))?/gm;
  for (const text of Object.values(state.files)) {
    for (const [, name, label, value, min, max, step] of text.matchAll(re)) {
      if ([value, min, max].some((x) => Number.isNaN(+x))) continue;
      out.set(name, { label, value: +value, min: +min, max: +max, step: step && !Number.isNaN(+step) ? +step : (max - min) / 100 });
    }
  }
  return out;
}

function updatePreview() {
  const r = state.result;
  const es = r.targets['glsl-es300'];
  const t0 = performance.now();
  const err = preview.setProgram(es.vertex, es.fragment, r.reflection);
  stats.lastLinkMs = performance.now() - t0;
  showPreviewError(err);
  if (err) return;
  valueOf = buildControls($('controls'), r.reflection.uniform_blocks, scene, memory, redraw, pragmaParameters());
  buildSamplers($('samplers'), r.reflection.textures, preview, redraw);
  redraw();
}

function showPreviewError(err) {
  const p = $('preview-error');
  p.hidden = !err;
  p.textContent = err || '';
}

function redraw() {
  const err = preview.draw($('mesh').value, valueOf);
  if (err) showPreviewError(err);
  stats.frames = preview.frames;
  if (editStart !== null) { stats.lastEditToFrameMs = performance.now() - editStart; editStart = null; }
}

function bindCamera() {
  const read = () => {
    scene.yaw = +$('yaw').value; scene.pitch = +$('pitch').value; scene.distance = +$('distance').value;
    scene.light = [+$('light-x').value, +$('light-y').value, +$('light-z').value];
    redraw();
  };
  for (const id of ['yaw', 'pitch', 'distance', 'light-x', 'light-y', 'light-z']) $(id).addEventListener('input', read);
  $('mesh').addEventListener('change', redraw);
  const canvas = $('preview');
  const nudge = (id, by) => { const el = $(id); el.value = +el.value + by; read(); };
  canvas.addEventListener('keydown', (e) => {
    const keys = { ArrowLeft: ['yaw', -0.1], ArrowRight: ['yaw', 0.1], ArrowUp: ['pitch', 0.1], ArrowDown: ['pitch', -0.1], '+': ['distance', -0.2], '-': ['distance', 0.2] };
    if (keys[e.key]) { nudge(...keys[e.key]); e.preventDefault(); }
  });
  let drag = null;
  canvas.addEventListener('pointerdown', (e) => { drag = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
  canvas.addEventListener('pointerup', () => { drag = null; });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    $('yaw').value = +$('yaw').value - (e.clientX - drag[0]) * 0.01;
    $('pitch').value = +$('pitch').value + (e.clientY - drag[1]) * 0.01;
    drag = [e.clientX, e.clientY];
    read();
  });
}

// ---- files and sharing ----

function addFile() {
  const name = prompt('Name of the file to #include (for example common.glsl):', 'common.glsl');
  if (!name || name in state.files) return;
  state.files[name] = '// #include "' + name + '" in a shader puts this text there\n';
  selectFile(name);
  schedule();
}

function removeFile() {
  if (state.active === state.vertex || state.active === state.fragment) return;
  delete state.files[state.active];
  selectFile(state.vertex);
  schedule();
}

function share() {
  const url = location.href.split('#')[0] + '#p=' + encodeProgram();
  history.replaceState(null, '', url);
  const field = $('share-url');
  field.hidden = false;
  field.value = url;
  field.select();
  navigator.clipboard?.writeText(url).then(() => setStatus($('status').className, $('status').textContent + ' · link copied'), () => {});
  return url;
}

// ---- start ----

async function main() {
  renderOutputTabs();
  arrowKeys($('file-tabs'), (tab) => selectFile(tab.dataset.file));
  arrowKeys($('output-tabs'), (tab) => { state.output = tab.dataset.output; renderOutputTabs(); renderOutput(); });
  bindCamera();
  $('code').addEventListener('input', () => { state.files[state.active] = $('code').value; renderGutter(); schedule(); });
  $('code').addEventListener('scroll', () => { $('gutter').scrollTop = $('code').scrollTop; });
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) { compileNow(); e.preventDefault(); }
  });
  $('add-file').addEventListener('click', addFile);
  $('remove-file').addEventListener('click', removeFile);
  $('share').addEventListener('click', share);
  await init();
  $('version').textContent = version();
  const program = await loadInitial();
  Object.assign(state, program, { active: program.vertex });
  selectFile(state.vertex);
  compileNow();
}

// For tests and the benchmark: the state, and the page's own functions.
window.playground = {
  state, stats, preview, compileNow, share, encodeProgram, redraw,
  setFile(name, text) { state.files[name] = text; if (state.active === name) $('code').value = text; renderTabs(); },
  selectFile,
  ready: main().then(() => true, (e) => { setStatus('error', 'the playground failed to start: ' + e.message); document.body.dataset.compile = 'failed'; return false; }),
};
