// The streaming demo: reads a .swg through a ReadableStream (fetch() or a dropped file), at a
// chosen bandwidth, feeds the WebAssembly decoder as bytes arrive and draws the triangles
// complete so far with three.js. The geometry is unindexed (three vertices per triangle), so
// that each triangle can carry its clers label's colour; its buffers double when full and the
// draw range says how much is in use.
//
// While streaming, vertices already decoded keep their positions, so each step only appends
// triangles. Once the file is done the decoder's last steps (lift, sharpening) move vertices
// and rewrite triangles: then everything is read again from 0.
//
// URL parameters: file (the .swg to stream, default /models/bunny.swg), rate (bytes per second,
// 0 for unlimited, default 4000), stop (a fraction: stop reading there), labels=1 (colour by
// clers label), box=X0,Y0,Z0,X1,Y1,Z1 (bounds to frame from the start).
//
// Sets <body data-state> to loading, then done, stopped (after ?stop=) or error, and the
// document title to match, once the last frame is drawn.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { createDecoder, LABELS } from '/dist/swingwrapper.js';

// Bandwidth steps of the slider, bytes per second; the last one is unlimited.
const kRates = [250, 500, 1000, 2000, 4000, 8000, 16000, 32000, 64000, 128000, 256000, 1000000, Infinity];
// Feeds per second when throttled: small enough steps that growth looks smooth.
const kStepsPerSecond = 30;
// The desktop viewer's clers colours (app/viewer/palette.cpp), then the decoder's own labels:
// a component's first triangle, and the parts of a triangle that sharpening split.
const kLabelColors = {
  C: [220, 60, 50], L: [60, 180, 75], E: [245, 200, 30], R: [50, 110, 230],
  S: [180, 70, 220], M: [20, 220, 220], first: [240, 240, 240], split: [150, 150, 150],
};
const kPlainColor = [200, 196, 188];
const kLegend = { C: 'C', L: 'L', E: 'E', R: 'R', S: 'S', M: 'M', first: 'first', split: 'split' };

const params = new URLSearchParams(location.search);
const ui = {
  view: document.getElementById('view'),
  file: document.getElementById('file'),
  rate: document.getElementById('rate'),
  rateText: document.getElementById('rate-text'),
  labels: document.getElementById('labels'),
  legend: document.getElementById('legend'),
  progress: document.getElementById('progress'),
  error: document.getElementById('error'),
};

// ---- three.js scene ----------------------------------------------------------------------

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
renderer.setClearColor(0x20242b);
ui.view.appendChild(renderer.domElement);

const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(35, window.innerWidth / window.innerHeight, 1e-3, 1e3);
camera.position.set(0, 0, 3);
const light = new THREE.DirectionalLight(0xffffff, 2.2);
light.position.set(0.5, 0.8, 1);
camera.add(light);
scene.add(camera);
scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.2));

const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = true;
let userMovedCamera = false;
controls.addEventListener('start', () => { userMovedCamera = true; });

// flatShading takes face normals from screen-space derivatives: no normal attribute needed.
const material = new THREE.MeshLambertMaterial({ vertexColors: true, flatShading: true, side: THREE.DoubleSide });

window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
});

function renderLoop() {
  controls.update();
  renderer.render(scene, camera);
  requestAnimationFrame(renderLoop);
}

// A frame is on screen: the next animation frame has run after the last change.
function nextFrame() {
  return new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
}

// ---- the growing mesh --------------------------------------------------------------------

const corner = new THREE.Vector3();

// Triangles as three.js draws them: 9 floats of position and 9 of colour per triangle.
class StreamMesh {
  constructor() {
    this.capacity = 0;
    this.count = 0;
    this.labels = new Uint8Array(0);
    this.mesh = null;
    this.box = new THREE.Box3();
  }

  reset() {
    if (this.mesh) {
      scene.remove(this.mesh);
      this.mesh.geometry.dispose();
    }
    this.mesh = null;
    this.capacity = 0;
    this.count = 0;
    this.labels = new Uint8Array(0);
    this.box.makeEmpty();
  }

  // New buffers of at least `triangles` (doubling), holding what the old ones held.
  reserve(triangles) {
    if (triangles <= this.capacity) return;
    let capacity = Math.max(1024, this.capacity);
    while (capacity < triangles) capacity *= 2;
    const geometry = new THREE.BufferGeometry();
    const position = new THREE.BufferAttribute(new Float32Array(9 * capacity), 3);
    const color = new THREE.BufferAttribute(new Float32Array(9 * capacity), 3);
    const labels = new Uint8Array(capacity);
    if (this.mesh) {
      position.array.set(this.mesh.geometry.attributes.position.array.subarray(0, 9 * this.count));
      color.array.set(this.mesh.geometry.attributes.color.array.subarray(0, 9 * this.count));
      labels.set(this.labels.subarray(0, this.count));
      scene.remove(this.mesh);
      this.mesh.geometry.dispose();
    }
    geometry.setAttribute('position', position);
    geometry.setAttribute('color', color);
    geometry.setDrawRange(0, 3 * this.count);
    this.mesh = new THREE.Mesh(geometry, material);
    this.mesh.frustumCulled = false;
    scene.add(this.mesh);
    this.capacity = capacity;
    this.labels = labels;
  }

  // Writes triangles from `first` on: `indices` into `positions`, with their labels (may be
  // shorter than the triangles, or empty).
  write(first, positions, indices, labels, colorByLabel) {
    const added = indices.length / 3;
    this.reserve(first + added);
    const geometry = this.mesh.geometry;
    const pos = geometry.attributes.position, col = geometry.attributes.color;
    for (let t = 0; t < added; ++t) {
      for (let k = 0; k < 3; ++k) {
        const v = indices[3 * t + k], o = 9 * (first + t) + 3 * k;
        pos.array[o] = positions[3 * v];
        pos.array[o + 1] = positions[3 * v + 1];
        pos.array[o + 2] = positions[3 * v + 2];
        this.box.expandByPoint(corner.fromArray(pos.array, o));
      }
      this.labels[first + t] = t < labels.length ? labels[t] : 255;
    }
    this.count = first + added;
    this.paint(first, this.count, colorByLabel);
    pos.clearUpdateRanges();
    pos.addUpdateRange(9 * first, 9 * added);
    pos.needsUpdate = true;
    geometry.setDrawRange(0, 3 * this.count);
  }

  // Colours triangles [from, to): their label's hue, or one plain colour.
  paint(from, to, colorByLabel) {
    if (!this.mesh || to <= from) return;
    const col = this.mesh.geometry.attributes.color;
    for (let t = from; t < to; ++t) {
      const name = LABELS[this.labels[t]];
      const c = colorByLabel && name ? linearColors[name] : linearColors.plain;
      for (let k = 0; k < 3; ++k) col.array.set(c, 9 * t + 3 * k);
    }
    col.clearUpdateRanges();
    col.addUpdateRange(9 * from, 9 * (to - from));
    col.needsUpdate = true;
  }
}

// Colours as the shader takes them (three.js works in linear RGB, the palette is sRGB).
const linearColors = {};
for (const [name, rgb] of Object.entries({ ...kLabelColors, plain: kPlainColor })) {
  const c = new THREE.Color().setRGB(rgb[0] / 255, rgb[1] / 255, rgb[2] / 255, THREE.SRGBColorSpace);
  linearColors[name] = [c.r, c.g, c.b];
}

const streamMesh = new StreamMesh();
const fittedBox = new THREE.Box3();
// ?box=X0,Y0,Z0,X1,Y1,Z1: bounds to frame from the start (the whole model's, when known), so
// that the camera stays still while the model fills them.
const givenBox = boxFromParam(params.get('box'));

function boxFromParam(value) {
  const v = (value ?? '').split(',').map(Number);
  if (v.length !== 6 || !v.every(Number.isFinite)) return new THREE.Box3();
  return new THREE.Box3(new THREE.Vector3(v[0], v[1], v[2]), new THREE.Vector3(v[3], v[4], v[5]));
}

// Points the camera at the mesh's bounds (and ?box=), keeping the view direction. While
// streaming the framing only grows (so the model does not jump as it fills in); `exact` fits
// it again.
function fitCamera(exact) {
  const box = streamMesh.box.clone().union(givenBox);
  if (box.isEmpty() || userMovedCamera) return;
  if (!exact && fittedBox.containsBox(box)) return;
  fittedBox.copy(exact ? box : fittedBox.union(box));
  const sphere = fittedBox.getBoundingSphere(new THREE.Sphere());
  const radius = Math.max(sphere.radius, 1e-6);
  // The narrower of the vertical and horizontal half-angles of view.
  const half = Math.atan(Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2) * Math.min(1, camera.aspect));
  const distance = 0.9 * radius / Math.sin(half);
  const direction = camera.position.clone().sub(controls.target).normalize();
  controls.target.copy(sphere.center);
  camera.position.copy(sphere.center).addScaledVector(direction, distance);
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.updateProjectionMatrix();
}

// ---- streaming ---------------------------------------------------------------------------

let rate = rateFromParam(params.get('rate'));
const stopFraction = params.has('stop') ? Number(params.get('stop')) : 1;
ui.labels.checked = params.get('labels') === '1';
let load = null;  // the load in progress: { cancelled }
let lossless = false;  // the file on screen is lossless (no labels)

// ?rate=BYTES_PER_S; absent: 4 kB/s; 0, 'unlimited' or anything not a positive number: unlimited.
function rateFromParam(value) {
  if (value == null) return 4000;
  const r = Number(value);
  return r > 0 ? r : Infinity;
}

function showRate() {
  ui.rateText.textContent = rate === Infinity ? 'unlimited' : `${formatBytes(rate)}/s`;
}

function formatBytes(n) {
  if (n < 1000) return `${Math.round(n)} B`;
  if (n < 1e6) return `${(n / 1000).toFixed(n < 1e4 ? 1 : 0)} kB`;
  return `${(n / 1e6).toFixed(2)} MB`;
}

function sleep(ms) {
  return new Promise((resolve) => setTimeout(resolve, ms));
}

function setState(state, title) {
  document.body.dataset.state = state;
  document.title = `SwingWrapper: ${title}`;
}

function showError(message) {
  ui.error.textContent = message;
}

// Streams `stream` (a ReadableStream of bytes) named `name`, of `size` bytes if known.
async function run(stream, name, size) {
  if (load) load.cancelled = true;
  const me = { cancelled: false };
  load = me;
  streamMesh.reset();
  fittedBox.makeEmpty();
  userMovedCamera = false;
  fitCamera(true);
  showError('');
  setState('loading', `loading ${name}`);

  const dec = await createDecoder({ sharpen: 'auto' });
  const reader = stream.getReader();
  const stats = { name, bytes: 0, size, start: performance.now(), due: 0, decodeMs: 0 };
  let outcome = 'done';
  try {
    outcome = await pump(reader, dec, stats, me);
  } catch (e) {
    showError(`${name}: ${e.message ?? e}`);
    outcome = 'error';
  } finally {
    reader.cancel().catch(() => {});
  }
  if (me.cancelled) {
    dec.dispose();
    return;
  }
  if (outcome === 'done' && !dec.done && dec.error == null) {
    showError(`${name}: the stream ended after ${dec.bytesReceived} of ${dec.totalBytes} bytes`);
    outcome = 'error';
  }
  if (dec.error != null) {
    showError(`${name}: ${dec.error}`);
    outcome = 'error';
  }
  showProgress(dec, stats, outcome);
  dec.dispose();
  await nextFrame();
  if (!me.cancelled) setState(outcome, `${outcome}, ${streamMesh.count} triangles`);
}

// Reads, throttles and feeds until the stream ends, the stop fraction is reached, the decoder
// fails or another load starts. Returns 'done' or 'stopped'.
async function pump(reader, dec, stats, me) {
  let lastShown = 0;
  for (;;) {
    const { value, done } = await reader.read();
    if (done || me.cancelled) return 'done';
    for (let at = 0; at < value.length;) {
      if (me.cancelled) return 'done';
      const total = dec.totalBytes || stats.size || Infinity;
      const stopAt = stopFraction < 1 ? Math.floor(stopFraction * total) : Infinity;
      const step = rate === Infinity ? value.length : Math.max(1, Math.ceil(rate / kStepsPerSecond));
      const size = Math.min(value.length - at, step, Math.max(0, stopAt - stats.bytes));
      if (size === 0) return 'stopped';
      if (rate !== Infinity) {
        // Each piece takes its share of time at the current rate (the slider may move).
        const wait = stats.due - performance.now();
        if (wait > 0) await sleep(wait);
        if (me.cancelled) return 'done';
        stats.due = Math.max(stats.due, performance.now()) + 1000 * size / rate;
      }
      feed(dec, value.subarray(at, at + size), stats);
      at += size;
      if (dec.error != null) return 'done';
      const now = performance.now();
      if (now - lastShown > 100) {
        showProgress(dec, stats, 'loading');
        lastShown = now;
      }
      if (rate === Infinity) await sleep(0);
    }
  }
}

// Feeds one piece and draws what it completed (everything again once the file is done).
function feed(dec, bytes, stats) {
  const t0 = performance.now();
  const before = streamMesh.count;
  dec.feed(bytes);
  stats.bytes += bytes.length;
  if (dec.error == null) {
    if (dec.done) {
      const positions = dec.positions(), indices = dec.indices(0), labels = dec.labels(0);
      streamMesh.count = 0;
      streamMesh.box.makeEmpty();
      streamMesh.write(0, positions, indices, labels, ui.labels.checked);
      fitCamera(true);
    } else if (dec.triangleCount > before) {
      streamMesh.write(before, dec.positions(), dec.indices(before), dec.labels(before), ui.labels.checked);
      fitCamera(false);
    }
  }
  stats.decodeMs += performance.now() - t0;
}

function showProgress(dec, stats, outcome) {
  const total = dec.totalBytes || stats.size;
  const seconds = (performance.now() - stats.start) / 1000;
  const expected = dec.expectedTriangles ? ` of ${dec.expectedTriangles}` : '';
  const mode = dec.mode ? ` (${dec.mode})` : '';
  ui.progress.textContent =
    `${stats.name}${mode}: ${formatBytes(stats.bytes)} / ${total ? formatBytes(total) : '?'}, ` +
    `${streamMesh.count}${expected} triangles, ${(stats.bytes / 1000 / Math.max(seconds, 1e-3)).toFixed(1)} kB/s, ` +
    `decode ${stats.decodeMs.toFixed(1)} ms` + (outcome === 'loading' ? '' : `, ${outcome}`);
  lossless = dec.mode === 'lossless';
  showLegend();
}

function showLegend() {
  ui.legend.textContent = '';
  if (!ui.labels.checked) return;
  if (lossless) {
    ui.legend.textContent = 'lossless files carry no labels';
    return;
  }
  const counts = new Map();
  for (let t = 0; t < streamMesh.count; ++t) {
    const name = LABELS[streamMesh.labels[t]];
    if (name) counts.set(name, (counts.get(name) ?? 0) + 1);
  }
  for (const [name, rgb] of Object.entries(kLabelColors)) {
    if (!counts.has(name)) continue;
    const span = document.createElement('span');
    const swatch = document.createElement('i');
    swatch.style.background = `rgb(${rgb.join(',')})`;
    span.append(swatch, `${kLegend[name]} ${counts.get(name)}`);
    ui.legend.append(span);
  }
}

async function openUrl(url) {
  const name = decodeURIComponent(url.split('/').pop() || url);
  try {
    const response = await fetch(url);
    if (!response.ok) throw new Error(`HTTP ${response.status} ${response.statusText}`);
    const length = Number(response.headers.get('Content-Length')) || 0;
    await run(response.body, name, length);
  } catch (e) {
    showError(`${name}: ${e.message ?? e}`);
    setState('error', 'error');
  }
}

function openFile(file) {
  givenBox.makeEmpty();  // ?box= was the URL's file's
  run(file.stream(), file.name, file.size).catch((e) => {
    showError(`${file.name}: ${e.message ?? e}`);
    setState('error', 'error');
  });
}

// ---- controls ----------------------------------------------------------------------------

ui.rate.value = String(rate === Infinity ? kRates.length - 1
  : kRates.reduce((best, r, i) => (Math.abs(Math.log(r / rate)) < Math.abs(Math.log(kRates[best] / rate)) ? i : best), 0));
ui.rate.addEventListener('input', () => { rate = kRates[Number(ui.rate.value)]; showRate(); });
showRate();

ui.labels.addEventListener('change', () => {
  streamMesh.paint(0, streamMesh.count, ui.labels.checked);
  showLegend();
});

ui.file.addEventListener('change', () => {
  if (ui.file.files.length) openFile(ui.file.files[0]);
});
window.addEventListener('dragover', (e) => {
  e.preventDefault();
  document.body.classList.add('dragging');
});
window.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
window.addEventListener('drop', (e) => {
  e.preventDefault();
  document.body.classList.remove('dragging');
  if (e.dataTransfer.files.length) openFile(e.dataTransfer.files[0]);
});

renderLoop();
openUrl(params.get('file') || '/models/bunny.swg');
