// The reflectance field viewer: relights an exported field (view-export) in the browser with WebGL 2.
// The weights k_i are computed here exactly as the weights tool does (paper section 6, Appendix A): a point light
// takes the lambda of the triangle holding its direction (Eq. 11, ratios of solid angles) or of the boundary arc
// around its azimuth (Eq. 12-13); an environment map sums L * solid angle * lambda over its texels above the
// horizon (Eq. 4). The GPU then forms I = sum_i k_i I_i per pixel and tone-maps it like to-png.
// URL parameters (all optional): field, mode=point|map, theta, phi (degrees), map, rotate (degrees),
// exposure (stops; default: the 99.5th percentile of the first picture at white, as the report's auto exposure),
// scale (display pixels per image pixel), drag=U,V (a test: press the sky there), debug (show the status line),
// bench=N (render N frames, for timing from outside: headless Chromium's virtual time stops performance.now).
'use strict';

const q = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);
const state = {
  field: 0, mode: q.get('mode') || 'point', theta: +(q.get('theta') ?? 35), phi: +(q.get('phi') ?? 30),
  map: 0, rotate: +(q.get('rotate') ?? 0), exposure: q.has('exposure') ? +q.get('exposure') : null, scale: +(q.get('scale') ?? 6),
  auto: false,  // the exposure was chosen by autoExposure
};

// --- geometry (frame: z up, x at phi = 0) ---------------------------------------------------------------------
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const det3 = (a, b, c) => dot(a, cross(sub(b, a), sub(c, a)));
const solidAngle = (a, b, c) => 2 * Math.atan2(det3(a, b, c), 1 + dot(a, b) + dot(b, c) + dot(c, a));
const dirOf = (theta, phi) => [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)];
const phiOf = (d) => { let p = Math.atan2(d[1], d[0]); if (p < 0) p += 2 * Math.PI; return p >= 2 * Math.PI ? 0 : p; };
const INSIDE_TOL = 1e-13;  // as lib/mesh/locate.hpp

function prepareField(f) {
  const n = [];  // per triangle: the inward normals of its three edge planes, and its centroid
  for (const [a, b, c] of f.triangles) {
    const v = [f.dirs[a], f.dirs[b], f.dirs[c]];
    const e = [0, 1, 2].map((k) => { const m = cross(v[k], sub(v[(k + 1) % 3], v[k])); const l = Math.hypot(...m); return m.map((x) => x / l); });
    n.push({ e, c: [v[0][0] + v[1][0] + v[2][0], v[0][1] + v[1][1] + v[2][1], v[0][2] + v[1][2] + v[2][2]] });
  }
  f.planes = n;
  f.boundaryPhi = f.boundary.map((i) => phiOf(f.dirs[i]));
}

// lambda at direction d: [[vertex, weight], ...]
function lambdaAt(f, d) {
  for (let t = 0; t < f.triangles.length; ++t) {
    const p = f.planes[t];
    if (dot(p.e[0], d) < -INSIDE_TOL || dot(p.e[1], d) < -INSIDE_TOL || dot(p.e[2], d) < -INSIDE_TOL || dot(p.c, d) <= 0) continue;
    const [ia, ib, ic] = f.triangles[t];
    const a = f.dirs[ia], b = f.dirs[ib], c = f.dirs[ic];
    const w = [solidAngle(d, b, c), solidAngle(a, d, c), solidAngle(a, b, d)].map((x) => Math.max(0, x));
    const s = w[0] + w[1] + w[2];
    if (!(s > 0)) {  // degenerate: the nearest corner
      const k = [a, b, c].reduce((best, v, i, all) => (dot(d, v) > dot(d, all[best]) ? i : best), 0);
      return [[[ia, ib, ic][k], 1]];
    }
    return [[ia, w[0] / s], [ib, w[1] / s], [ic, w[2] / s]];
  }
  // outside T: the arc between the two boundary vertices around d's azimuth (Eq. 12-13)
  const B = f.boundary, P = f.boundaryPhi, m = B.length, phi = phiOf(d);
  if (m === 1) return [[B[0], 1]];
  let k = P.findIndex((p) => p > phi);
  if (k < 0) k = 0;
  const j = (k + m - 1) % m;
  let pj = P[j], pk = P[k], p = phi;
  if (pk <= pj) { pk += 2 * Math.PI; if (p < pj) p += 2 * Math.PI; }
  const span = pk - pj;
  if (!(span > 0)) return [[B[j], 1]];
  const wk = Math.min(1, Math.max(0, (p - pj) / span));
  return [[B[j], 1 - wk], [B[k], wk]];
}

// k per vertex (RGB) for the current light
function weightsFor(f) {
  const n = f.dirs.length, k = new Float64Array(3 * n);
  if (state.mode === 'point') {
    for (const [v, w] of lambdaAt(f, dirOf(state.theta * Math.PI / 180, state.phi * Math.PI / 180)))
      for (let c = 0; c < 3; ++c) k[3 * v + c] += w;
    return k;
  }
  // a latlong map, Blender's convention: phi = pi - 2 pi (x + 0.5) / W, the top row at the zenith; a row across
  // the horizon counts with its upper part only; turned about z: phi_world = phi_map + rotate
  const map = maps[state.map], W = map.width, H = map.height, rot = state.rotate * Math.PI / 180;
  const dphi = 2 * Math.PI / W;
  for (let y = 0; y < H; ++y) {
    const t0 = Math.PI * y / H, t1 = Math.PI * (y + 1) / H;
    if (t0 >= Math.PI / 2) break;
    const tb = Math.min(t1, Math.PI / 2), theta = 0.5 * (t0 + tb);
    const omega = dphi * (Math.cos(t0) - Math.cos(tb));
    for (let x = 0; x < W; ++x) {
      const o = 3 * (y * W + x), L = [map.pixels[o], map.pixels[o + 1], map.pixels[o + 2]];
      if (L[0] === 0 && L[1] === 0 && L[2] === 0) continue;
      const d = dirOf(theta, Math.PI - 2 * Math.PI * (x + 0.5) / W + rot);
      for (const [v, w] of lambdaAt(f, d))
        for (let c = 0; c < 3; ++c) k[3 * v + c] += L[c] * omega * w;
    }
  }
  return k;
}

// The stops that put the 99.5th percentile of the picture's largest channel at white: the picture summed here in
// double (as relight does) and measured as to-png --auto 99.5 measures it (lib/image/png.cpp auto_exposure).
function autoExposure(f, k) {
  const w = view.width, h = view.height, n = f.dirs.length, peak = new Float64Array(w * h);
  for (let p = 0; p < w * h; ++p) {
    let r = 0, g = 0, b = 0;
    for (let v = 0; v < n; ++v) {
      if (k[3 * v] === 0 && k[3 * v + 1] === 0 && k[3 * v + 2] === 0) continue;
      const o = 3 * (v * w * h + p);
      r += k[3 * v] * f.pixels[o], g += k[3 * v + 1] * f.pixels[o + 1], b += k[3 * v + 2] * f.pixels[o + 2];
    }
    peak[p] = Math.max(Math.fround(r), Math.fround(g), Math.fround(b));  // relight writes float32
  }
  peak.sort();
  const v = peak[Math.min(peak.length - 1, Math.floor(0.995 * peak.length))];
  return v > 0 ? -Math.log2(v) : 0;
}

// --- WebGL 2 ---------------------------------------------------------------------------------------------------
const VS = `#version 300 es
in vec2 p; void main() { gl_Position = vec4(p, 0.0, 1.0); }`;
const FS = `#version 300 es
precision highp float; precision highp int; precision highp sampler2D;
uniform sampler2D atlas;    // every image of the field, in tiles of size, cols per row
uniform sampler2D terms;    // the non-zero terms: (k_r, k_g, k_b, vertex), 1024 per row
uniform int count, cols; uniform ivec2 size; uniform float scale;
out vec4 color;
float srgb(float v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055; }
void main() {
  ivec2 px = ivec2(gl_FragCoord.xy); px.y = size.y - 1 - px.y;   // top row first, like the EXR files
  vec3 s = vec3(0.0);
  for (int i = 0; i < count; ++i) {
    vec4 t = texelFetch(terms, ivec2(i % 1024, i / 1024), 0);
    int v = int(t.w + 0.5);
    s += t.rgb * texelFetch(atlas, ivec2(v % cols, v / cols) * size + px, 0).rgb;
  }
  vec3 c = clamp(s * scale, 0.0, 1.0);
  color = vec4(srgb(c.r), srgb(c.g), srgb(c.b), 1.0);
}`;

let gl, prog, view, fields = [], maps = [];

function shader(type, src) {
  const s = gl.createShader(type);
  gl.shaderSource(s, src);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
  return s;
}

function floatTexture(w, h, format, data) {
  const t = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, t);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  const internal = format === gl.RGB ? gl.RGB32F : gl.RGBA32F;
  gl.texImage2D(gl.TEXTURE_2D, 0, internal, w, h, 0, format, gl.FLOAT, data);
  for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER]) gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
  return t;
}

function uploadAtlas(f) {
  const w = view.width, h = view.height, n = f.dirs.length;
  const maxTiles = Math.floor(gl.getParameter(gl.MAX_TEXTURE_SIZE) / Math.max(w, h));
  f.cols = Math.min(maxTiles, Math.ceil(Math.sqrt(n)));
  const rows = Math.ceil(n / f.cols);
  if (rows > maxTiles) throw new Error(`${n} images of ${w}x${h} do not fit one texture; export with a smaller --max-size`);
  const W = f.cols * w, H = rows * h, a = new Float32Array(W * H * 3);
  for (let v = 0; v < n; ++v) {
    const ox = (v % f.cols) * w, oy = Math.floor(v / f.cols) * h;
    for (let y = 0; y < h; ++y)
      a.set(f.pixels.subarray(3 * (v * w * h + y * w), 3 * (v * w * h + (y + 1) * w)), 3 * ((oy + y) * W + ox));
  }
  f.texture = floatTexture(W, H, gl.RGB, a);
}

function render() {
  const f = fields[state.field];
  const k = weightsFor(f);
  if (state.exposure === null || state.auto === 'now') {
    state.exposure = autoExposure(f, k);
    state.auto = true;
    $('exposure').value = state.exposure;
    $('exposure-v').textContent = state.exposure.toFixed(1);
  }
  const terms = [];
  for (let v = 0; v < f.dirs.length; ++v)
    if (k[3 * v] !== 0 || k[3 * v + 1] !== 0 || k[3 * v + 2] !== 0) terms.push(k[3 * v], k[3 * v + 1], k[3 * v + 2], v);
  const rows = Math.max(1, Math.ceil(terms.length / 4 / 1024));
  const data = new Float32Array(rows * 1024 * 4);
  data.set(terms);
  gl.activeTexture(gl.TEXTURE1);
  if (f.terms) gl.deleteTexture(f.terms);
  f.terms = floatTexture(1024, rows, gl.RGBA, data);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, f.texture);
  gl.useProgram(prog);
  gl.uniform1i(gl.getUniformLocation(prog, 'atlas'), 0);
  gl.uniform1i(gl.getUniformLocation(prog, 'terms'), 1);
  gl.uniform1i(gl.getUniformLocation(prog, 'count'), terms.length / 4);
  gl.uniform1i(gl.getUniformLocation(prog, 'cols'), f.cols);
  gl.uniform2i(gl.getUniformLocation(prog, 'size'), view.width, view.height);
  gl.uniform1f(gl.getUniformLocation(prog, 'scale'), Math.pow(2, state.exposure));
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));  // wait for the GPU (bench timing)
  drawSky();
  const sum = [0, 1, 2].map((c) => k.filter((_, i) => i % 3 === c).reduce((s, x) => s + x, 0));
  const byId = {};
  for (let i = 0; i < terms.length; i += 4) byId[f.ids[terms[i + 3]]] = [terms[i], terms[i + 1], terms[i + 2]];
  $('light-v').textContent = state.mode === 'point'
    ? `theta ${state.theta.toFixed(1)}°, phi ${state.phi.toFixed(1)}°` : `${maps[state.map].name}, turned ${state.rotate}°`;
  const light = state.mode === 'point'
    ? `a point light at θ ${state.theta.toFixed(1)}°, φ ${state.phi.toFixed(1)}°` : `${maps[state.map].name}, turned ${state.rotate}°`;
  const ev = `${state.exposure >= 0 ? '+' : ''}${state.exposure.toFixed(1)} stops${state.auto ? ' (auto: the 99.5th percentile at white)' : ''}`;
  $('caption').textContent = `The ${f.name} field (${f.dirs.length} images) lit by ${light}; exposure ${ev}`;
  $('status').textContent = JSON.stringify({ ready: true, field: f.name, mode: state.mode, theta: state.theta, phi: state.phi,
    map: maps[state.map]?.name ?? null, rotate: state.rotate, exposure: state.exposure, auto: state.auto, images: f.dirs.length,
    terms: terms.length / 4, sum_k: sum, k: byId });
}

// --- the sky: the upper hemisphere from above (equidistant: radius = theta), phi = 0 to the right ----------------
function drawSky() {
  const c = $('sky'), g = c.getContext('2d'), R = c.width / 2 - 4, f = fields[state.field];
  g.clearRect(0, 0, c.width, c.height);
  g.fillStyle = '#9ab';
  for (const d of f.dirs) {
    const r = R * Math.acos(Math.min(1, d[2])) / (Math.PI / 2), p = phiOf(d);
    g.fillRect(c.width / 2 + r * Math.cos(p) - 1, c.height / 2 - r * Math.sin(p) - 1, 2, 2);
  }
  if (state.mode !== 'point') return;
  const r = R * state.theta / 90, p = state.phi * Math.PI / 180;
  g.fillStyle = '#fd4';
  g.beginPath();
  g.arc(c.width / 2 + r * Math.cos(p), c.height / 2 - r * Math.sin(p), 6, 0, 2 * Math.PI);
  g.fill();
}

function skyDrag(e) {
  if (!(e.buttons & 1) && e.type !== 'pointerdown') return;
  const c = $('sky'), b = c.getBoundingClientRect(), R = c.width / 2 - 4;
  const x = e.clientX - b.left - c.width / 2, y = c.height / 2 - (e.clientY - b.top);
  state.theta = Math.min(90, 90 * Math.hypot(x, y) / R);
  state.phi = (Math.atan2(y, x) * 180 / Math.PI + 360) % 360;
  state.mode = 'point';
  document.querySelector('input[value=point]').checked = true;
  render();
}

async function floats(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: ${r.status} ${r.statusText}`);
  return new Float32Array(await r.arrayBuffer());
}

async function main() {
  view = await (await fetch('view.json')).json();
  fields = await Promise.all(view.fields.map(async (f) => ({ ...f, pixels: await floats(f.data) })));
  maps = await Promise.all(view.maps.map(async (m) => ({ ...m, pixels: await floats(m.data) })));
  const pick = (list, v) => { const i = list.findIndex((x) => x.name === v); return i >= 0 ? i : Math.min(list.length - 1, Math.max(0, +v || 0)); };
  state.field = pick(fields, q.get('field'));
  state.map = pick(maps, q.get('map'));
  if (!maps.length) state.mode = 'point';
  const out = $('out');
  out.width = view.width, out.height = view.height;
  out.style.width = `${view.width * state.scale}px`;
  out.style.height = `${view.height * state.scale}px`;
  gl = out.getContext('webgl2', { preserveDrawingBuffer: true, antialias: false, premultipliedAlpha: false });
  if (!gl) throw new Error('this browser has no WebGL 2');
  prog = gl.createProgram();
  gl.attachShader(prog, shader(gl.VERTEX_SHADER, VS));
  gl.attachShader(prog, shader(gl.FRAGMENT_SHADER, FS));
  gl.linkProgram(prog);
  if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(prog));
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 3, -1, -1, 3]), gl.STATIC_DRAW);
  const loc = gl.getAttribLocation(prog, 'p');
  gl.enableVertexAttribArray(loc);
  gl.vertexAttribPointer(loc, 2, gl.FLOAT, false, 0, 0);
  gl.viewport(0, 0, view.width, view.height);
  for (const f of fields) { prepareField(f); uploadAtlas(f); }

  fields.forEach((f, i) => $('field').add(new Option(`${f.name} (${f.dirs.length} images)`, i)));
  maps.forEach((m, i) => $('map').add(new Option(m.name, i)));
  $('field').value = state.field;
  $('map').value = state.map;
  document.querySelector(`input[value=${state.mode}]`).checked = true;
  $('rotate').value = state.rotate;
  if (q.has('debug')) $('status').hidden = false;
  const sync = () => {
    $('rotate-v').textContent = `${state.rotate}°`;
    render();
    $('exposure').value = state.exposure;
    $('exposure-v').textContent = state.exposure.toFixed(1);
  };
  $('field').onchange = (e) => { state.field = +e.target.value; sync(); };
  $('map').onchange = (e) => { state.map = +e.target.value; state.mode = 'map'; document.querySelector('input[value=map]').checked = true; sync(); };
  document.querySelectorAll('input[name=mode]').forEach((r) => { r.onchange = (e) => { state.mode = e.target.value; sync(); }; });
  $('rotate').oninput = (e) => { state.rotate = +e.target.value; sync(); };
  $('exposure').oninput = (e) => { state.exposure = +e.target.value; state.auto = false; sync(); };
  $('auto').onclick = () => { state.auto = 'now'; sync(); };
  $('sky').addEventListener('pointerdown', skyDrag);
  $('sky').addEventListener('pointermove', skyDrag);
  sync();
  for (let i = 1; i < +(q.get('bench') ?? 1); ++i) {  // bench=N: N frames, the light turned 1 degree each (timing)
    if (state.mode === 'map') state.rotate = (state.rotate + 1) % 360; else state.phi = (state.phi + 1) % 360;
    render();
  }
  if (q.get('drag')) {  // drag=U,V: a pointerdown at (U, V) of the sky disc in radii from its centre (for tests)
    const [u, v] = q.get('drag').split(',').map(Number), c = $('sky'), b = c.getBoundingClientRect(), R = c.width / 2 - 4;
    c.dispatchEvent(new PointerEvent('pointerdown', { clientX: b.left + c.width / 2 + u * R, clientY: b.top + c.height / 2 - v * R, buttons: 1 }));
  }
}

main().catch((e) => {
  $('status').textContent = JSON.stringify({ ready: false, error: String(e.message || e) });
  $('caption').textContent = `The viewer could not start: ${e.message || e}`;
});
