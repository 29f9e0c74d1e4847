// Shared by the WebAssembly decoder's tests: where things are, the native decoder's dumps
// (tests/web/decode_dump.cpp) and the same form built from the wasm decoder's output.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';

export function required(name) {
  const value = process.env[name];
  if (!value) throw new Error(`${name} is not set: run these tests through ctest (web.* tests)`);
  return value;
}

export const dist = required('SWW_WEB_DIST');
export const dumpTool = required('SWW_DECODE_DUMP');
export const cli = required('SWW_CLI');
export const corpusDir = required('SWW_CORPUS_DIR');
export const assetsDir = required('SWW_ASSETS_DIR');
// As the C++ tests: the environment first, then the build's default.
export const modelsDir = process.env.SWW_MODELS_DIR || process.env.SWW_MODELS_DEFAULT || '';
export const haveModels = modelsDir !== '' && existsSync(modelsDir);
export const api = await import(path.join(dist, 'swingwrapper.js'));

export const scratch = mkdtempSync(path.join(tmpdir(), 'sww-web-'));
process.on('exit', () => rmSync(scratch, { recursive: true, force: true }));

// The committed .swg files of the fuzz corpus: every mode and header option the coder had.
export function goldenFiles() {
  return readdirSync(corpusDir).filter((f) => f.endsWith('.swg')).sort()
    .map((f) => ({ name: f, bytes: readFileSync(path.join(corpusDir, f)) }));
}

let encodeCount = 0;
// `swingwrapper encode` of `mesh` with `args`: the file's bytes, or null where the encoder
// refuses the mesh (its message on stderr).
export function encode(mesh, args) {
  const out = path.join(scratch, `encoded${encodeCount++}.swg`);
  try {
    execFileSync(cli, ['encode', mesh, '-o', out, '--repair', ...args], { stdio: ['ignore', 'ignore', 'inherit'] });
  } catch {
    return null;
  }
  return readFileSync(out);
}

// The native decoder's dump of `bytes`: { json, positions: Buffer, indices: Buffer, labels }.
export function nativeDump(bytes, { stream = false, sharpen = 'auto' } = {}) {
  const input = path.join(scratch, 'input.swg'), output = path.join(scratch, 'dump.bin');
  writeFileSync(input, bytes);
  execFileSync(dumpTool, [...(stream ? ['--stream'] : []), '--sharpen', sharpen, input, output]);
  return parseDump(readFileSync(output));
}

function parseDump(buffer) {
  const n = buffer.readUInt32LE(0);
  const json = JSON.parse(buffer.subarray(4, 4 + n).toString('utf8'));
  let at = 4 + n;
  const take = (bytes) => { const part = buffer.subarray(at, at + bytes); at += bytes; return part; };
  return {
    json,
    positions: take(24 * json.vertices),
    indices: take(12 * json.triangles),
    labels: take(json.labels),
  };
}

export function bytesOf(typed) {
  return Buffer.from(typed.buffer, typed.byteOffset, typed.byteLength);
}

// A deterministic generator (xorshift32), so that a failure can be replayed.
export function random(seed) {
  let x = seed >>> 0 || 1;
  return () => {
    x ^= x << 13; x >>>= 0;
    x ^= x >>> 17;
    x ^= x << 5; x >>>= 0;
    return x / 4294967296;
  };
}
