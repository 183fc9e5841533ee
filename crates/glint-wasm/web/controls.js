// Controls made from the reflected uniforms: colour pickers for colours and light-times-
// material products, sliders for scalars, the camera and a light for the matrices and
// positions named as the lecture (ModelView, Projection, LightPosition) or three.js names them;
// a checkerboard or an uploaded image for each 2D sampler.
import { lookAt, normalMatrix, perspective, shape } from './preview.js';

const COLOUR = /colou?r|product|ambient|diffuse|specular|albedo|emissi|tint|light(col|int)/i;
const MODEL_VIEW = /^(u_?)?model_?view(_?matrix)?$|^mv(_?matrix)?$/i;
const PROJECTION = /^(u_?)?proj(ection)?(_?matrix)?$/i;
const VIEW = /^(u_?)?view(_?matrix)?$/i;
const MODEL = /^(u_?)?model(_?matrix)?$|^(u_?)?world(_?matrix)?$/i;
const NORMAL_MATRIX = /^(u_?)?normal_?matrix$/i;
const MVP = /^(u_?)?(mvp|model_?view_?projection)(_?matrix)?$/i;
const LIGHT = /light_?(pos(ition)?|dir(ection)?)/i;
const EYE = /^(u_?)?(eye|camera|view)_?pos(ition)?$/i;
const DEFAULT_COLOURS = [
  [/ambient/i, '#330033'], [/diffuse/i, '#ffcc00'], [/specular/i, '#ffcc00'], [/.*/, '#cc6633'],
];

const hex = (rgb) => '#' + rgb.map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255).toString(16).padStart(2, '0')).join('');
const rgb = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16) / 255);

function mul(a, b) {
  const out = new Float32Array(16);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
    let s = 0;
    for (let k = 0; k < 4; k++) s += a[k * 4 + r] * b[c * 4 + k];
    out[c * 4 + r] = s;
  }
  return out;
}

// The camera and the light, driven by sliders, the mouse and the arrow keys.
export class Scene {
  constructor() {
    this.yaw = 0.5; this.pitch = 0.3; this.distance = 3;
    this.light = [1.5, 2, 2];
    this.aspect = 1;
  }
  eye() {
    const d = this.distance;
    return [d * Math.cos(this.pitch) * Math.sin(this.yaw), d * Math.sin(this.pitch), d * Math.cos(this.pitch) * Math.cos(this.yaw)];
  }
  view() { return lookAt(this.eye(), [0, 0, 0], [0, 1, 0]); }
  projection() { return perspective(Math.PI / 4, this.aspect, 0.1, 100); }
  // The light in eye coordinates, which the lecture's shader expects (w = 1: a point).
  lightEye() {
    const v = this.view(), l = this.light;
    return [0, 1, 2].map((r) => v[r] * l[0] + v[4 + r] * l[1] + v[8 + r] * l[2] + v[12 + r]).concat([1]);
  }
}

// The value a member gets from the scene alone, or null when a control of its own sets it.
function sceneValue(m, scene) {
  const type = m.type, name = m.name;
  if (type === 'mat4') {
    if (MVP.test(name)) return Array.from(mul(scene.projection(), scene.view()));
    if (MODEL_VIEW.test(name) || VIEW.test(name)) return Array.from(scene.view());
    if (PROJECTION.test(name)) return Array.from(scene.projection());
    if (MODEL.test(name)) return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  }
  if (type === 'mat3' && NORMAL_MATRIX.test(name)) return Array.from(normalMatrix(scene.view()));
  if ((type === 'vec4' || type === 'vec3') && LIGHT.test(name)) {
    const l = /dir/i.test(name) ? scene.lightEye().slice(0, 3).concat([0]) : scene.lightEye();
    return type === 'vec3' ? l.slice(0, 3) : l;
  }
  if ((type === 'vec4' || type === 'vec3') && EYE.test(name)) return [0, 0, 0, 1];
  return null;
}

function defaultScalar(m) {
  if (m.default !== null && m.default !== undefined && !Number.isNaN(parseFloat(m.default))) return parseFloat(m.default);
  if (/shin|exponent|power/i.test(m.name)) return 100;
  return 0.5;
}

function range(m) {
  if (/shin|exponent|power/i.test(m.name)) return [1, 500, 1];
  if (/^(u?int)$/.test(m.type)) return [0, 16, 1];
  return [0, 1, 0.01];
}

// Builds the controls for `blocks` into `root`; `onChange` runs on every change. Values that
// the user set survive a recompile (by name and type); `pragmas` gives sliders' ranges by
// uniform name (`#pragma parameter`). Returns `valueOf(member)`.
export function buildControls(root, blocks, scene, memory, onChange, pragmas = new Map()) {
  root.replaceChildren();
  const values = new Map();
  const add = (label, input, key) => {
    const row = document.createElement('label');
    row.className = 'control';
    const text = document.createElement('span');
    text.textContent = label;
    row.append(text, input);
    if (key) input.dataset.uniform = key;
    root.append(row);
  };
  for (const block of blocks) {
    for (const m of block.members) {
      const key = m.name + ':' + m.type;
      if (sceneValue(m, scene)) continue;
      const s = shape(m.type);
      if (!s || m.array_length || s[1] > 1) continue;
      const [n] = s;
      if ((n === 3 || n === 4) && COLOUR.test(m.name)) {
        const input = document.createElement('input');
        input.type = 'color';
        input.value = memory.get(key) || DEFAULT_COLOURS.find(([re]) => re.test(m.name))[1];
        const set = () => { memory.set(key, input.value); values.set(m.name, rgb(input.value).concat([1]).slice(0, n)); };
        set();
        input.addEventListener('input', () => { set(); onChange(); });
        add(`${m.name} (${m.type})`, input, key);
      } else {
        const pragma = pragmas.get(m.name);
        const [lo, hi, step] = pragma ? [pragma.min, pragma.max, pragma.step] : range(m);
        const inputs = [];
        const set = () => { values.set(m.name, inputs.map((i) => +i.value)); memory.set(key, inputs.map((i) => i.value)); };
        const saved = memory.get(key);
        for (let c = 0; c < n; c++) {
          const input = document.createElement('input');
          input.type = 'range'; input.min = lo; input.max = hi; input.step = step;
          input.value = saved ? saved[c] : pragma ? pragma.value : defaultScalar(m);
          input.setAttribute('aria-label', n > 1 ? `${m.name}.${'xyzw'[c]}` : m.name);
          input.dataset.uniform = n > 1 ? `${key}.${'xyzw'[c]}` : key;
          input.addEventListener('input', () => { set(); onChange(); });
          inputs.push(input);
        }
        set();
        const span = document.createElement('span');
        span.className = 'inputs';
        span.append(...inputs);
        add(pragma ? `${pragma.label} (${m.name})` : `${m.name} (${m.type})`, span, null);
      }
    }
  }
  if (!root.children.length) {
    const p = document.createElement('p');
    p.className = 'hint';
    p.textContent = 'No uniforms to control besides the camera and the light.';
    root.append(p);
  }
  const identity = (n) => Array.from({ length: n * n }, (_, i) => (i % (n + 1) === 0 ? 1 : 0));
  return (m) => sceneValue(m, scene) || values.get(m.name) ||
    (/^mat[234]$/.test(m.type) ? identity(+m.type[3]) : null);
}

// A row for each 2D sampler of `textures` (the reflection's) into `root`: a file input for an
// image, which `preview` then draws with, and a button for the checkerboard again; `onChange`
// runs once the texture changed. The rows are made again only when the samplers change, so a
// recompile keeps the chosen files (the preview keeps their textures by sampler name).
export function buildSamplers(root, textures, preview, onChange) {
  const names = textures.filter((t) => t.dimension === '2d' && t.sample_type === 'float').map((t) => t.name);
  const fieldset = root.closest('fieldset');
  if (fieldset) fieldset.hidden = !names.length;
  if (root.dataset.samplers === names.join(',')) return;
  root.dataset.samplers = names.join(',');
  root.replaceChildren();
  for (const name of names) {
    const row = document.createElement('div');
    row.className = 'control sampler';
    row.dataset.sampler = name;
    const label = document.createElement('label');
    label.htmlFor = 'sampler-' + name;
    label.textContent = `${name} (sampler2D)`;
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = 'image/*';
    input.id = 'sampler-' + name;
    input.dataset.sampler = name;
    const shows = document.createElement('span');
    shows.className = 'image';
    shows.setAttribute('aria-live', 'polite');
    const reset = document.createElement('button');
    reset.type = 'button';
    reset.textContent = 'checkerboard';
    reset.dataset.samplerReset = name;
    reset.setAttribute('aria-label', `${name}: checkerboard`);
    reset.title = `Draw ${name} with the checkerboard again`;
    const say = (text, error = false) => {
      row.dataset.image = preview.imageOf(name);
      shows.textContent = text ?? preview.imageOf(name);
      shows.classList.toggle('error', error);
    };
    input.addEventListener('change', async () => {
      const file = input.files[0];
      if (!file) return;
      say(`decoding ${file.name}…`);
      try {
        // Decoded as the file has it (no colour conversion), its top row last, for GL.
        const bitmap = await createImageBitmap(file, { imageOrientation: 'flipY', premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
        preview.setImage(name, bitmap, file.name);
        bitmap.close();
        say();
        onChange();
      } catch (e) {
        say(`${file.name} is no image this browser decodes (${e.message})`, true);
      }
    });
    reset.addEventListener('click', () => {
      preview.resetImage(name);
      input.value = '';
      say();
      onChange();
    });
    say();
    row.append(label, input, reset, shows);
    root.append(row);
  }
}
