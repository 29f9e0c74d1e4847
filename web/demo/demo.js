// The streaming demo: reads a .swg through a ReadableStream (fetch() or a dropped file), at a
// chosen bandwidth, and hands it to the package's three.js loader (swingwrapper/three,
// SWGLoader.parseStream), which decodes it as the bytes arrive: each partial geometry it gives
// is drawn at once, then the final one once the decoder's last steps (lift, sharpening) are
// done. Coloured by clers label, each triangle takes its label's colour: the indexed geometry is
// drawn unindexed then, three vertices per triangle.
//
// URL parameters: file (the .swg to stream, default /models/bunny.swg), rate (bytes per second,
// 0 for unlimited, default 4000), stop (a fraction: stop reading there), labels=1 (colour by
// clers label), box=X0,Y0,Z0,X1,Y1,Z1 (bounds to frame from the start).
//
// Sets <body data-state> to loading, then done, stopped (after ?stop=) or error, and the
// document title to match, once the last frame is drawn; <body data-partials> lists the
// triangle counts of the partial geometries drawn, data-triangles the final count.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { LABELS, SWGLoader } from 'swingwrapper/three';

// Bandwidth steps of the slider, bytes per second; the last one is unlimited.
const kRates = [250, 500, 1000, 2000, 4000, 8000, 16000, 32000, 64000, 128000, 256000, 1000000, Infinity];
// Pieces per second when throttled: small enough steps that growth looks smooth.
const kStepsPerSecond = 30;
// The desktop viewer's clers colours (app/viewer/palette.cpp), then the decoder's own labels:
// a component's first triangle, and the parts of a triangle that sharpening split.
const kLabelColors = {
  C: [220, 60, 50], L: [60, 180, 75], E: [245, 200, 30], R: [50, 110, 230],
  S: [180, 70, 220], M: [20, 220, 220], first: [240, 240, 240], split: [150, 150, 150],
};
const kPlainColor = [200, 196, 188];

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
const plainMaterial = new THREE.MeshLambertMaterial({ flatShading: true, side: THREE.DoubleSide });
plainMaterial.color.setRGB(kPlainColor[0] / 255, kPlainColor[1] / 255, kPlainColor[2] / 255, THREE.SRGBColorSpace);
const labelMaterial = new THREE.MeshLambertMaterial({ vertexColors: true, flatShading: true, side: THREE.DoubleSide });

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

// ---- the mesh on screen -------------------------------------------------------------------

// Colours as the shader takes them (three.js works in linear RGB, the palette is sRGB).
const linearColors = [];
for (const name of LABELS) {
  const rgb = kLabelColors[name] ?? kPlainColor;
  const c = new THREE.Color().setRGB(rgb[0] / 255, rgb[1] / 255, rgb[2] / 255, THREE.SRGBColorSpace);
  linearColors.push([c.r, c.g, c.b]);
}
const plainLinear = new THREE.Color().setRGB(kPlainColor[0] / 255, kPlainColor[1] / 255, kPlainColor[2] / 255, THREE.SRGBColorSpace);

// The loader's geometry (indexed; its draw range says how much is in use) and, coloured by
// label, the same triangles unindexed with one colour each.
const shown = {
  geometry: null,  // the loader's
  mesh: new THREE.Mesh(new THREE.BufferGeometry(), plainMaterial),
  coloured: null,  // the unindexed copy, while labels are on
  triangles: 0,
};
shown.mesh.frustumCulled = false;
scene.add(shown.mesh);

// The triangles in use of `geometry`, unindexed, each in its label's colour.
function labelled(geometry, triangles) {
  const p = geometry.attributes.position.array, index = geometry.index.array;
  const labels = geometry.userData.labels ?? new Uint8Array(0);
  const pos = new Float32Array(9 * triangles), col = new Float32Array(9 * triangles);
  for (let t = 0; t < triangles; ++t) {
    const c = t < labels.length && linearColors[labels[t]] ? linearColors[labels[t]] : [plainLinear.r, plainLinear.g, plainLinear.b];
    for (let k = 0; k < 3; ++k) {
      const v = index[3 * t + k];
      pos.set(p.subarray(3 * v, 3 * v + 3), 9 * t + 3 * k);
      col.set(c, 9 * t + 3 * k);
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.setAttribute('color', new THREE.BufferAttribute(col, 3));
  return g;
}

function triangleCount(geometry) {
  const drawn = geometry.drawRange.count;
  return Math.min(geometry.index.count, Number.isFinite(drawn) ? drawn : Infinity) / 3;
}

// Draws `geometry` (a partial or the final one from the loader).
function show(geometry) {
  shown.geometry = geometry;
  shown.triangles = triangleCount(geometry);
  redraw();
}

function redraw() {
  if (shown.coloured) shown.coloured.dispose();
  shown.coloured = null;
  if (!shown.geometry) {
    shown.mesh.geometry = new THREE.BufferGeometry();
    return;
  }
  if (ui.labels.checked) {
    shown.coloured = labelled(shown.geometry, shown.triangles);
    shown.mesh.geometry = shown.coloured;
    shown.mesh.material = labelMaterial;
  } else {
    shown.mesh.geometry = shown.geometry;
    shown.mesh.material = plainMaterial;
  }
}

function clearShown() {
  shown.geometry = null;
  shown.triangles = 0;
  redraw();
}

// The bounds of what is on screen (the loader sets a partial geometry's; the final one's are
// computed here).
function shownBox() {
  const g = shown.geometry;
  if (!g) return new THREE.Box3();
  if (!g.boundingBox) g.computeBoundingBox();
  return g.boundingBox.clone();
}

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
  const box = shownBox().union(givenBox);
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
const loader = new SWGLoader().setSharpen('auto');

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

// `source` (a ReadableStream of bytes) at the current rate, in pieces, ending at the stop
// fraction (then stats.stopped) or when another load starts.
function throttled(source, stats, me) {
  const reader = source.getReader();
  let value = null, at = 0;
  return new ReadableStream({
    async pull(controller) {
      for (;;) {
        if (me.cancelled) return controller.close();
        if (value == null || at === value.length) {
          const next = await reader.read();
          if (next.done) return controller.close();
          value = next.value;
          at = 0;
          continue;
        }
        const total = stats.total || stats.size || Infinity;
        const stopAt = stopFraction < 1 ? Math.floor(stopFraction * total) : Infinity;
        const step = rate === Infinity ? value.length : Math.max(1, Math.ceil(rate / kStepsPerSecond));
        const size = Math.min(value.length - at, step, Math.max(0, stopAt - stats.bytes));
        if (size === 0) {
          stats.stopped = true;
          reader.cancel().catch(() => {});
          return controller.close();
        }
        if (rate !== Infinity) {
          // Each piece takes its share of time at the current rate (the slider may move).
          const wait = stats.due - performance.now();
          if (wait > 0) await sleep(wait);
          stats.due = Math.max(stats.due, performance.now()) + 1000 * size / rate;
        } else {
          await sleep(0);
        }
        stats.bytes += size;
        controller.enqueue(value.subarray(at, at + size));
        at += size;
        return undefined;
      }
    },
    cancel() { return reader.cancel(); },
  });
}

// Streams `stream` (a ReadableStream of bytes) named `name`, of `size` bytes if known.
async function run(stream, name, size) {
  if (load) load.cancelled = true;
  const me = { cancelled: false };
  load = me;
  clearShown();
  fittedBox.makeEmpty();
  userMovedCamera = false;
  fitCamera(true);
  showError('');
  setState('loading', `loading ${name}`);
  delete document.body.dataset.triangles;
  document.body.dataset.partials = '';

  const stats = { name, bytes: 0, size, total: 0, start: performance.now(), due: 0, mode: '', stopped: false, partials: [] };
  let lastShown = 0;
  let outcome = 'done';
  try {
    const geometry = await loader.parseStream(throttled(stream, stats, me), {
      total: size,
      onProgress: ({ total }) => { stats.total = total; },
      onPartial: (partial) => {
        if (me.cancelled) return;
        show(partial);
        fitCamera(false);
        stats.mode = partial.userData.mode;
        stats.partials.push(shown.triangles);
        const now = performance.now();
        if (now - lastShown > 100) {
          showProgress(stats, 'loading');
          lastShown = now;
        }
      },
    });
    if (me.cancelled) return;
    show(geometry);
    fitCamera(true);
    stats.mode = geometry.userData.mode;
    document.body.dataset.triangles = String(shown.triangles);
  } catch (e) {
    if (me.cancelled) return;
    if (stats.stopped && e.code === 'truncated') {
      outcome = 'stopped';
    } else {
      showError(`${name}: ${e.message ?? e}`);
      outcome = 'error';
    }
  }
  document.body.dataset.partials = stats.partials.join(',');
  showProgress(stats, outcome);
  await nextFrame();
  if (!me.cancelled) setState(outcome, `${outcome}, ${shown.triangles} triangles`);
}

function showProgress(stats, outcome) {
  const total = stats.total || stats.size;
  const seconds = (performance.now() - stats.start) / 1000;
  const mode = stats.mode ? ` (${stats.mode})` : '';
  ui.progress.textContent =
    `${stats.name}${mode}: ${formatBytes(stats.bytes)} / ${total ? formatBytes(total) : '?'}, ` +
    `${shown.triangles} triangles, ${(stats.bytes / 1000 / Math.max(seconds, 1e-3)).toFixed(1)} kB/s` +
    (outcome === 'loading' ? '' : `, ${outcome}`);
  showLegend(stats.mode);
}

function showLegend(mode) {
  ui.legend.textContent = '';
  if (!ui.labels.checked) return;
  if (mode === 'lossless') {
    ui.legend.textContent = 'lossless files carry no labels';
    return;
  }
  const labels = shown.geometry?.userData.labels ?? new Uint8Array(0);
  const counts = new Map();
  for (let t = 0; t < Math.min(shown.triangles, labels.length); ++t) {
    const name = LABELS[labels[t]];
    if (name) counts.set(name, (counts.get(name) ?? 0) + 1);
  }
  for (const [name, rgb] of Object.entries(kLabelColors)) {
    if (!counts.has(name)) continue;
    const span = document.createElement('span');
    const swatch = document.createElement('i');
    swatch.style.background = `rgb(${rgb.join(',')})`;
    span.append(swatch, `${name} ${counts.get(name)}`);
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
  redraw();
  showLegend(shown.geometry?.userData.mode);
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
