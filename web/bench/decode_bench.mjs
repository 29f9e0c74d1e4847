// Decode speed of the WebAssembly decoder in node next to the native decoder, and the size of
// the module. Prints figures; asserts nothing.
//
//   node web/bench/decode_bench.mjs BUILD_DIR [MESH.obj]
//
// BUILD_DIR is a release tree built with SWW_BUILD_WEB (it has bin/swingwrapper and
// web/dist/). Inputs: MESH (default: the glmark2 bunny) as SwingWrapper at 4,000 bytes, and a
// torus of 100,352 triangles as a lossless file. Native times are `swingwrapper decode --json`'s
// decode_seconds (the decode alone, no file I/O), wasm times decode() on the bytes in memory;
// both are the best of several runs, after a warm-up.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { gzipSync } from 'node:zlib';

const build = path.resolve(process.argv[2] ?? 'build');
const mesh = process.argv[3] ?? '/usr/share/glmark2/models/bunny.obj';
const cli = path.join(build, 'bin', 'swingwrapper');
const dist = path.join(build, 'web', 'dist');
const api = await import(path.join(dist, 'swingwrapper.js'));
const scratch = mkdtempSync(path.join(tmpdir(), 'sww-bench-'));
const kRuns = 15;

// A torus of n x m quads, two triangles each, as OBJ text.
function torusObj(n, m) {
  const lines = [];
  for (let i = 0; i < n; ++i) {
    for (let j = 0; j < m; ++j) {
      const u = (2 * Math.PI * i) / n, v = (2 * Math.PI * j) / m;
      const r = 1 + 0.35 * Math.cos(v);
      lines.push(`v ${r * Math.cos(u)} ${r * Math.sin(u)} ${0.35 * Math.sin(v)}`);
    }
  }
  const id = (i, j) => ((i % n) * m + (j % m)) + 1;
  for (let i = 0; i < n; ++i) {
    for (let j = 0; j < m; ++j) {
      lines.push(`f ${id(i, j)} ${id(i + 1, j)} ${id(i + 1, j + 1)}`);
      lines.push(`f ${id(i, j)} ${id(i + 1, j + 1)} ${id(i, j + 1)}`);
    }
  }
  return lines.join('\n') + '\n';
}

function encode(input, args, name) {
  const out = path.join(scratch, name);
  execFileSync(cli, ['encode', input, '-o', out, ...args], { stdio: 'ignore' });
  return out;
}

function nativeSeconds(file) {
  let best = Infinity, triangles = 0;
  for (let k = 0; k < kRuns + 1; ++k) {
    const json = JSON.parse(execFileSync(cli, ['decode', file, '-o', path.join(scratch, 'out.ply'), '--json']));
    if (k > 0) best = Math.min(best, json.timings.decode_seconds);
    triangles = json.triangles;
  }
  return { best, triangles };
}

async function wasmSeconds(file) {
  const bytes = readFileSync(file);
  let best = Infinity, triangles = 0;
  for (let k = 0; k < kRuns + 3; ++k) {
    const start = performance.now();
    const mesh = await api.decode(bytes);
    const seconds = (performance.now() - start) / 1000;
    if (k >= 3) best = Math.min(best, seconds);
    triangles = mesh.indices.length / 3;
  }
  return { best, triangles };
}

try {
  const torus = path.join(scratch, 'torus100k.obj');
  writeFileSync(torus, torusObj(224, 224));
  const cases = [
    { name: `${path.basename(mesh)} SwingWrapper 4,000 B`, file: encode(mesh, ['--size', '4000'], 'bunny.swg') },
    { name: 'torus 100k lossless 12 bits', file: encode(torus, ['--lossless'], 'torus.swg') },
  ];
  console.log('decode time, best of %d runs (node %s)', kRuns, process.versions.node);
  console.log('case                                    bytes  triangles   native ms    wasm ms  wasm/native  wasm M tri/s');
  for (const c of cases) {
    const native = nativeSeconds(c.file);
    const wasm = await wasmSeconds(c.file);
    if (native.triangles !== wasm.triangles) throw new Error(`${c.name}: ${native.triangles} != ${wasm.triangles} triangles`);
    console.log(`${c.name.padEnd(38)} ${String(statSync(c.file).size).padStart(6)} ${String(wasm.triangles).padStart(10)}` +
      ` ${(native.best * 1e3).toFixed(2).padStart(11)} ${(wasm.best * 1e3).toFixed(2).padStart(10)}` +
      ` ${(wasm.best / native.best).toFixed(2).padStart(12)} ${(wasm.triangles / wasm.best / 1e6).toFixed(2).padStart(13)}`);
  }
  console.log('\nmodule size                     raw bytes   gzip -9 bytes');
  for (const f of ['swingwrapper_decoder.wasm', 'swingwrapper_decoder.mjs', 'swingwrapper.js']) {
    const data = readFileSync(path.join(dist, f));
    console.log(`${f.padEnd(32)} ${String(data.length).padStart(9)} ${String(gzipSync(data, { level: 9 }).length).padStart(15)}`);
  }
  // Draco's decoder as three.js ships it (web/node_modules after `npm ci`), for comparison.
  const draco = path.join(path.dirname(new URL(import.meta.url).pathname), '..', 'node_modules', 'three',
    'examples', 'jsm', 'libs', 'draco');
  for (const f of ['draco_decoder.wasm', 'draco_wasm_wrapper.js', 'gltf/draco_decoder.wasm', 'gltf/draco_wasm_wrapper.js']) {
    let data = null;
    try { data = readFileSync(path.join(draco, f)); } catch { continue; }
    console.log(`${('Draco ' + f).padEnd(32)} ${String(data.length).padStart(9)} ${String(gzipSync(data, { level: 9 }).length).padStart(15)}`);
  }
} finally {
  rmSync(scratch, { recursive: true, force: true });
}
