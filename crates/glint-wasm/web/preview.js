// The preview: glint's GLSL ES 3.00 output drawn with WebGL2 on a mesh, its uniform block
// filled in std140 from the reflection (offsets, strides) with the values the controls give.

// ---- matrices (column-major, as GLSL reads them) ----

export function perspective(fovy, aspect, near, far) {
  const f = 1 / Math.tan(fovy / 2);
  const m = new Float32Array(16);
  m[0] = f / aspect; m[5] = f;
  m[10] = (far + near) / (near - far); m[11] = -1;
  m[14] = (2 * far * near) / (near - far);
  return m;
}

export function lookAt(eye, at, up) {
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const norm = (a) => { const l = Math.hypot(...a) || 1; return a.map((x) => x / l); };
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const n = norm(sub(eye, at));
  const u = norm(cross(up, n));
  const v = cross(n, u);
  return new Float32Array([
    u[0], v[0], n[0], 0,
    u[1], v[1], n[1], 0,
    u[2], v[2], n[2], 0,
    -dot(u, eye), -dot(v, eye), -dot(n, eye), 1,
  ]);
}

// The upper 3x3 of a column-major 4x4's inverse transpose: the normal matrix.
export function normalMatrix(m) {
  const a = [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
  const [a00, a01, a02, a10, a11, a12, a20, a21, a22] = a;
  const b01 = a22 * a11 - a12 * a21, b11 = -a22 * a10 + a12 * a20, b21 = a21 * a10 - a11 * a20;
  const det = a00 * b01 + a01 * b11 + a02 * b21 || 1;
  const inv = [
    b01, -a22 * a01 + a02 * a21, a12 * a01 - a02 * a11,
    b11, a22 * a00 - a02 * a20, -a12 * a00 + a02 * a10,
    b21, -a21 * a00 + a01 * a20, a11 * a00 - a01 * a10,
  ].map((x) => x / det);
  // transpose
  return new Float32Array([inv[0], inv[3], inv[6], inv[1], inv[4], inv[7], inv[2], inv[5], inv[8]]);
}

// ---- meshes: positions (xyz), normals, texture coordinates, indices ----

function grid(nu, nv, f) {
  const pos = [], nrm = [], uv = [], idx = [];
  for (let j = 0; j <= nv; j++) {
    for (let i = 0; i <= nu; i++) {
      const [p, n] = f(i / nu, j / nv);
      // v = 1 at the top (the sphere's pole, the plane's far edge), as GL's images have it.
      pos.push(...p); nrm.push(...n); uv.push(i / nu, 1 - j / nv);
    }
  }
  for (let j = 0; j < nv; j++) {
    for (let i = 0; i < nu; i++) {
      const a = j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
      idx.push(a, c, b, b, c, d);
    }
  }
  return { pos, nrm, uv, idx };
}

export const MESHES = {
  sphere: () => grid(48, 24, (u, v) => {
    const th = u * 2 * Math.PI, ph = v * Math.PI;
    const n = [Math.sin(ph) * Math.sin(th), Math.cos(ph), Math.sin(ph) * Math.cos(th)];
    return [n, n];
  }),
  torus: () => grid(64, 24, (u, v) => {
    const th = u * 2 * Math.PI, ph = v * 2 * Math.PI, R = 0.7, r = 0.3;
    const n = [Math.cos(ph) * Math.sin(th), Math.sin(ph), Math.cos(ph) * Math.cos(th)];
    return [[(R + r * Math.cos(ph)) * Math.sin(th), r * Math.sin(ph), (R + r * Math.cos(ph)) * Math.cos(th)], n];
  }),
  plane: () => grid(16, 16, (u, v) => [[u * 2 - 1, 0, v * 2 - 1], [0, 1, 0]]),
  cube: () => {
    const pos = [], nrm = [], uv = [], idx = [];
    const faces = [[0, 1, 2], [0, 2, 1], [1, 2, 0]];
    for (const [a, b, c] of faces) {
      for (const s of [1, -1]) {
        const base = pos.length / 3;
        for (const [x, y] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
          const p = [0, 0, 0], n = [0, 0, 0];
          p[a] = s * 0.75; p[b] = x * s * 0.75; p[c] = y * 0.75; n[a] = s;
          pos.push(...p); nrm.push(...n); uv.push((x + 1) / 2, (y + 1) / 2);
        }
        idx.push(base, base + 1, base + 2, base, base + 2, base + 3);
      }
    }
    return { pos, nrm, uv, idx };
  },
};

// ---- std140 filling ----

const SCALARS = { float: 1, int: 1, uint: 1, bool: 1 };
// Components and columns of a GLSL type: vec3 -> [3, 1], mat4 -> [4, 4], mat2x3 -> [3, 2].
export function shape(type) {
  if (type in SCALARS) return [1, 1, type];
  let m = /^([biu]?)vec([234])$/.exec(type);
  if (m) return [+m[2], 1, { '': 'float', i: 'int', u: 'uint', b: 'bool' }[m[1]]];
  m = /^mat([234])(?:x([234]))?$/.exec(type);
  if (m) return [+(m[2] || m[1]), +m[1], 'float'];
  return null;
}

// Writes `values` (numbers: column after column) of `type` at `offset`.
function writeValue(view, offset, type, matrixStride, values) {
  const s = shape(type);
  if (!s) return;
  const [rows, cols, scalar] = s;
  for (let c = 0; c < cols; c++) {
    for (let r = 0; r < rows; r++) {
      const x = values[c * rows + r] ?? 0;
      const at = offset + c * (matrixStride || 16) + r * 4;
      if (at + 4 > view.byteLength) continue;
      if (scalar === 'float') view.setFloat32(at, x, true);
      else if (scalar === 'int') view.setInt32(at, x, true);
      else view.setUint32(at, x ? (scalar === 'bool' ? 1 : x) : 0, true);
    }
  }
}

// A block's bytes: each top-level member whose value `valueOf(member)` gives (an array of
// numbers, or for arrays an array of such arrays).
export function blockBytes(block, size, valueOf) {
  const bytes = new ArrayBuffer(Math.max(size, block.size));
  const view = new DataView(bytes);
  for (const m of block.members) {
    const v = valueOf(m);
    if (!v) continue;
    const base = m.type.replace(/\[\d+\]$/, '');
    if (m.array_length) {
      for (let k = 0; k < m.array_length; k++) {
        writeValue(view, m.offset + k * m.array_stride, base, m.matrix_stride, v[k] || v[0] || []);
      }
    } else {
      writeValue(view, m.offset, base, m.matrix_stride, v);
    }
  }
  return new Uint8Array(bytes);
}

// ---- the WebGL2 renderer ----

export class Preview {
  constructor(canvas) {
    this.canvas = canvas;
    this.gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true });
    this.program = null;
    this.meshName = '';
    this.frames = 0;
    this.clear = [0.08, 0.09, 0.11, 1];
    // What the last frame drew with (the test draws the same with wgpu).
    this.last = { mesh: null, blocks: [] };
    // Uploaded images by the GLSL name of their sampler; the others draw the checkerboard.
    // They outlive a recompile, as the controls' values do.
    this.images = new Map();
    if (this.gl) this.checker = this.checkerboard();
  }

  checkerboard() {
    const gl = this.gl, n = 8, px = new Uint8Array(n * n * 4);
    for (let i = 0; i < n * n; i++) {
      const on = ((i % n) + Math.floor(i / n)) % 2;
      px.set(on ? [230, 230, 230, 255] : [60, 60, 60, 255], i * 4);
    }
    const t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, n, n, 0, gl.RGBA, gl.UNSIGNED_BYTE, px);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    return t;
  }

  // `source` (an ImageBitmap, a canvas or an image) as the texture of the sampler `name`,
  // its top row at v = 1; `label` says what it is (a file's name).
  setImage(name, source, label) {
    const gl = this.gl;
    if (!gl) return;
    this.resetImage(name);
    const t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    // An ImageBitmap ignores these (it is made flipped); a canvas or an image needs them.
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, !(source instanceof ImageBitmap));
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, source);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.generateMipmap(gl.TEXTURE_2D);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    this.images.set(name, { texture: t, label });
  }

  // The sampler `name` draws the checkerboard again.
  resetImage(name) {
    const image = this.images.get(name);
    if (image) this.gl.deleteTexture(image.texture);
    this.images.delete(name);
  }

  // What the sampler `name` draws: a file's name, or 'checkerboard'.
  imageOf(name) { return this.images.get(name)?.label ?? 'checkerboard'; }

  // Links the program's GLSL ES 3.00; returns an error message or null.
  setProgram(vs, fs, reflection) {
    const gl = this.gl;
    if (!gl) return 'this browser has no WebGL2';
    const shader = (type, text) => {
      const s = gl.createShader(type);
      gl.shaderSource(s, text); gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
      return s;
    };
    let p;
    try {
      p = gl.createProgram();
      gl.attachShader(p, shader(gl.VERTEX_SHADER, vs));
      gl.attachShader(p, shader(gl.FRAGMENT_SHADER, fs));
      gl.linkProgram(p);
      if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(p));
    } catch (e) {
      return 'WebGL2 refused the GLSL ES 3.00: ' + e.message;
    }
    if (this.program) gl.deleteProgram(this.program.p);
    // Every uniform block of the ES output, in order: the reflection's blocks by name.
    const blocks = [];
    const count = gl.getProgramParameter(p, gl.ACTIVE_UNIFORM_BLOCKS);
    for (let i = 0; i < count; i++) {
      const name = gl.getActiveUniformBlockName(p, i);
      const size = gl.getActiveUniformBlockParameter(p, i, gl.UNIFORM_BLOCK_DATA_SIZE);
      const refl = reflection.uniform_blocks.find((b) => name === b.name || name.startsWith(b.name + '_')) ||
        reflection.uniform_blocks[i];
      gl.uniformBlockBinding(p, i, i);
      blocks.push({ name, size, refl, buffer: gl.createBuffer() });
    }
    // Samplers, one unit each, by their GLSL name: the ES output keeps it (or adds a `_N`
    // where it would collide); the reflection's 2D textures in order otherwise.
    const samplers = [];
    const textures = (reflection.textures || []).filter((t) => t.dimension === '2d' && t.sample_type === 'float');
    const uniforms = gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS);
    for (let i = 0; i < uniforms; i++) {
      const u = gl.getActiveUniform(p, i);
      if (u.type !== gl.SAMPLER_2D) continue;
      const es = u.name.replace(/\[0\]$/, '');
      const t = textures.find((t) => t.name === es) || textures.find((t) => es.startsWith(t.name + '_')) ||
        textures[samplers.length];
      samplers.push({ name: t ? t.name : es, loc: gl.getUniformLocation(p, u.name) });
    }
    this.program = { p, blocks, samplers, inputs: reflection.vertex_inputs };
    this.meshName = '';
    return null;
  }

  setMesh(name) {
    if (name === this.meshName || !this.program) return;
    const gl = this.gl, m = MESHES[name]();
    if (this.vao) gl.deleteVertexArray(this.vao);
    this.vao = gl.createVertexArray();
    gl.bindVertexArray(this.vao);
    for (const input of this.program.inputs) {
      const n = /norm/i.test(input.name) ? m.nrm : /uv|tex|coord/i.test(input.name) ? m.uv : /pos|vert/i.test(input.name) ? m.pos : null;
      const size = n === m.uv ? 2 : 3;
      if (!n) { gl.disableVertexAttribArray(input.location); gl.vertexAttrib4f(input.location, 1, 1, 1, 1); continue; }
      gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(n), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(input.location);
      // A vec4 position gets w = 1 from WebGL's default for missing components.
      gl.vertexAttribPointer(input.location, size, gl.FLOAT, false, 0, 0);
    }
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer());
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(m.idx), gl.STATIC_DRAW);
    this.count = m.idx.length;
    this.meshName = name;
    this.last.mesh = m;
  }

  // Draws with `valueOf(member)` for each uniform block member; returns a GL error or null.
  draw(mesh, valueOf) {
    const gl = this.gl;
    if (!gl || !this.program) return null;
    this.setMesh(mesh);
    const { p, blocks, samplers } = this.program;
    gl.useProgram(p);
    this.last.blocks = blocks.map((b, i) => {
      const bytes = b.refl ? blockBytes(b.refl, b.size, valueOf) : new Uint8Array(b.size);
      gl.bindBuffer(gl.UNIFORM_BUFFER, b.buffer);
      gl.bufferData(gl.UNIFORM_BUFFER, bytes, gl.DYNAMIC_DRAW);
      gl.bindBufferBase(gl.UNIFORM_BUFFER, i, b.buffer);
      return bytes;
    });
    samplers.forEach(({ name, loc }, i) => {
      gl.activeTexture(gl.TEXTURE0 + i);
      gl.bindTexture(gl.TEXTURE_2D, this.images.get(name)?.texture || this.checker);
      gl.uniform1i(loc, i);
    });
    gl.bindVertexArray(this.vao);
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    gl.enable(gl.DEPTH_TEST);
    gl.clearColor(...this.clear);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.drawElements(gl.TRIANGLES, this.count, gl.UNSIGNED_INT, 0);
    this.frames++;
    const err = gl.getError();
    return err === gl.NO_ERROR ? null : 'WebGL error ' + err;
  }

  // The frame's RGBA8 pixels, bottom row first.
  pixels() {
    const gl = this.gl, w = this.canvas.width, h = this.canvas.height;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px;
  }
}
