// The browser demo (web/demo) end to end: the npm package (<build>/web/package) is packed and
// installed offline into an empty folder, serve.py serves the demo with that installed package
// as /dist/ (the page imports swingwrapper/three through its import map) and an encoded model,
// and headless Chromium (WebGL on SwiftShader) loads it once to the end and once stopped
// half-way through the file. The loader's partial geometries must grow while the bytes arrive
// and the final one hold the native decoder's triangles. Both pages must reach their final state without an error
// on the page, and their screenshots must show the model: the whole one covering a good part
// of the centre, the half one clearly less but not nothing. The screenshots stay in
// SWW_DEMO_OUT (docs/web-demo.png and docs/web-demo-half.png are copies).
//
// Chromium runs with a virtual time budget: its clock only advances when the page is idle, so
// the throttled stream, the fetches and the frames finish within the budget however slow the
// machine is, and the screenshot is taken when the budget is used up.
import assert from 'node:assert/strict';
import { execFile, spawn } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';

import { readPng } from './png.mjs';

const run = promisify(execFile);

function required(name) {
  const value = process.env[name];
  if (!value) throw new Error(`${name} is not set: run this test through ctest (web.DemoStreamsInChromium)`);
  return value;
}

const dist = required('SWW_WEB_DIST');
const packageDir = required('SWW_WEB_PACKAGE');
const cli = required('SWW_CLI');
const chromium = required('SWW_CHROMIUM');
const python = required('SWW_PYTHON');
const outDir = required('SWW_DEMO_OUT');
const assetsDir = required('SWW_ASSETS_DIR');
// glmark2's bunny when glmark2-data is installed, else one of the project's own meshes.
const model = [process.env.SWW_DEMO_MODEL, path.join(assetsDir, 'torus_g2.obj')]
  .find((m) => m && existsSync(m));
const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

const kWidth = 800, kHeight = 600;
// Bytes per second: the 4000-byte file takes half a second of the page's (virtual) time.
const kRate = 8000;

const scratch = mkdtempSync(path.join(tmpdir(), 'sww-demo-'));
let server = null, baseUrl = '';
let nativeTriangles = 0;

// `npm pack` of the package, installed into an empty folder without the network: the folder
// of the installed package.
async function installPackage() {
  const { stdout } = await run('npm', ['pack', '--json', '--pack-destination', scratch], { cwd: packageDir });
  const tarball = path.join(scratch, JSON.parse(stdout)[0].filename);
  const consumer = path.join(scratch, 'consumer');
  mkdirSync(consumer);
  writeFileSync(path.join(consumer, 'package.json'), JSON.stringify({ name: 'consumer', private: true }));
  await run('npm', ['install', tarball, '--offline', '--no-audit', '--no-fund', '--ignore-scripts'], { cwd: consumer });
  return path.join(consumer, 'node_modules/swingwrapper');
}

// Both pages frame the whole model's bounds from the start, so that their screenshots show the
// model at the same scale.
let full = '', half = '';
async function pageQueries() {
  const api = await import(path.join(dist, 'swingwrapper.js'));
  const { positions } = await api.decode(readFileSync(path.join(scratch, 'models/bunny.swg')));
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let k = 0; k < 3; ++k) {
      lo[k] = Math.min(lo[k], positions[i + k]);
      hi[k] = Math.max(hi[k], positions[i + k]);
    }
  }
  const box = [...lo, ...hi].map((x) => x.toPrecision(6)).join(',');
  full = `?rate=${kRate}&box=${box}`;
  half = `?rate=${kRate}&stop=0.5&labels=1&box=${box}`;
}

before(async () => {
  assert.ok(existsSync(path.join(web, 'node_modules/three/build/three.module.js')),
    'web/node_modules has no three.js: run scripts/setup.sh --packages-only (npm ci in web/)');
  const models = path.join(scratch, 'models');
  mkdirSync(models);
  await run(cli, ['encode', model, '-o', path.join(models, 'bunny.swg'), '--size', '4000']);
  const decoded = await run(cli, ['decode', path.join(models, 'bunny.swg'), '-o', path.join(scratch, 'bunny.ply'), '--json']);
  nativeTriangles = JSON.parse(decoded.stdout).triangles;
  await pageQueries();
  const installed = await installPackage();
  mkdirSync(outDir, { recursive: true });
  server = spawn(python, [path.join(web, 'demo/serve.py'), installed, models, '0'], { stdio: ['ignore', 'pipe', 'ignore'] });
  baseUrl = await new Promise((resolve, reject) => {
    let text = '';
    server.stdout.on('data', (chunk) => {
      text += chunk;
      const m = /serving (http:\S+)/.exec(text);
      if (m) resolve(m[1]);
    });
    server.on('exit', (code) => reject(new Error(`serve.py exited with ${code} before serving`)));
  });
});

after(() => {
  server?.kill();
  rmSync(scratch, { recursive: true, force: true });
});

let profiles = 0;
// Headless Chromium on `url` with `action` (--screenshot=FILE or --dump-dom); its stdout.
async function chromiumRun(url, action) {
  const profile = path.join(scratch, `profile${profiles++}`);
  const { stdout } = await run(chromium, [
    '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    `--user-data-dir=${profile}`,
    // WebGL without a GPU: ANGLE on SwiftShader, which Chromium no longer falls back to itself.
    '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    `--window-size=${kWidth},${kHeight}`, '--virtual-time-budget=30000', action, url,
  ], { timeout: 120000, maxBuffer: 16 << 20 });
  return stdout;
}

// Pixels of the centre area (the middle half across, the middle half down, below the panel)
// that differ clearly from the background (the bottom right corner's colour).
function modelPixels(file) {
  const png = readPng(readFileSync(file));
  assert.equal(png.width, kWidth, `${file}: width`);
  assert.equal(png.height, kHeight, `${file}: height`);
  const at = (x, y) => png.data.subarray((y * png.width + x) * png.channels, (y * png.width + x) * png.channels + 3);
  const background = Array.from(at(png.width - 1, png.height - 1));
  let count = 0, total = 0;
  for (let y = Math.floor(0.35 * png.height); y < Math.floor(0.85 * png.height); ++y) {
    for (let x = Math.floor(0.25 * png.width); x < Math.floor(0.75 * png.width); ++x) {
      const p = at(x, y);
      const diff = Math.max(...[0, 1, 2].map((c) => Math.abs(p[c] - background[c])));
      if (diff > 24) ++count;
      ++total;
    }
  }
  return { count, fraction: count / total, background };
}

// The page's final <body> and error text, from the DOM Chromium dumps.
function finalState(dom) {
  const state = /<body[^>]*data-state="([a-z]+)"/.exec(dom)?.[1];
  const error = /<div id="error">([^<]*)<\/div>/.exec(dom)?.[1];
  const progress = /<div id="progress">([^<]*)<\/div>/.exec(dom)?.[1];
  const body = /<body[^>]*>/.exec(dom)?.[0] ?? '';
  const partials = (/data-partials="([0-9,]*)"/.exec(body)?.[1] ?? '').split(',').filter(Boolean).map(Number);
  const triangles = Number(/data-triangles="([0-9]+)"/.exec(body)?.[1] ?? NaN);
  return { state, error, progress, partials, triangles };
}


test('the page decodes the whole stream and ends in state done', async () => {
  const got = finalState(await chromiumRun(baseUrl + full, '--dump-dom'));
  assert.equal(got.error, '', `the page shows an error: ${got.error}`);
  assert.equal(got.state, 'done', `final state (progress: ${got.progress})`);
  assert.match(got.progress, /triangles/);
  // The loader's progressive callback: the model grew while the bytes arrived, then the final
  // geometry has the native decoder's triangles.
  console.log(`partial triangle counts: ${got.partials.join(' ')}; final ${got.triangles}, native ${nativeTriangles}`);
  assert.ok(got.partials.length >= 5, `only ${got.partials.length} partial geometries: ${got.partials}`);
  for (let i = 1; i < got.partials.length; ++i) {
    assert.ok(got.partials[i] > got.partials[i - 1], `partial counts fell: ${got.partials}`);
  }
  assert.equal(got.triangles, nativeTriangles, 'the final geometry\'s triangles');
});

test('the page stops half-way with ?stop=0.5', async () => {
  const got = finalState(await chromiumRun(baseUrl + half, '--dump-dom'));
  assert.equal(got.error, '', `the page shows an error: ${got.error}`);
  assert.equal(got.state, 'stopped', `final state (progress: ${got.progress})`);
});

test('screenshots: the whole model fills the centre, the half one clearly less', async () => {
  const fullPng = path.join(outDir, 'web-demo.png'), halfPng = path.join(outDir, 'web-demo-half.png');
  await chromiumRun(baseUrl + full, `--screenshot=${fullPng}`);
  await chromiumRun(baseUrl + half, `--screenshot=${halfPng}`);
  const whole = modelPixels(fullPng), part = modelPixels(halfPng);
  console.log(`model pixels in the centre: whole ${whole.count} (${(100 * whole.fraction).toFixed(1)} %), ` +
              `half-way ${part.count} (${(100 * part.fraction).toFixed(1)} %)`);
  assert.deepEqual(whole.background, [32, 36, 43], 'background colour (0x20242b): the page did not draw');
  assert.ok(whole.fraction > 0.25, `the whole model covers only ${(100 * whole.fraction).toFixed(1)} % of the centre`);
  assert.ok(part.count > 0.02 * whole.count, `the half-way model has ${part.count} pixels`);
  assert.ok(part.count < 0.85 * whole.count, `the half-way model has ${part.count} pixels, the whole one ${whole.count}`);
});
