// The WebAssembly decoder against the native one: for every committed .swg file and for
// encodings of every shared model, positions (as doubles) and indices are byte for byte the
// native decoder's, whole and streamed in any chunk sizes; damaged files give the same errors.
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';

import {
  api, assetsDir, bytesOf, encode, goldenFiles, haveModels, modelsDir, nativeDump, random,
} from './support.mjs';

// Whole-file decode() against decode_swg().
async function expectSameWhole(bytes, what, sharpen = 'auto') {
  const native = nativeDump(bytes, { sharpen });
  let got = null, error = null;
  try {
    got = await api.decode(bytes, { sharpen });
  } catch (e) {
    error = e;
  }
  if (native.json.code !== 'ok') {
    assert.ok(error, `${what}: native refuses (${native.json.message}), wasm decodes`);
    assert.equal(error.message, native.json.message, `${what}: error message`);
    assert.equal(error.code, native.json.code, `${what}: error code`);
    return null;
  }
  assert.equal(error, null, `${what}: wasm refuses: ${error?.message}`);
  assert.equal(got.indices.length, 3 * native.json.triangles, `${what}: triangles`);
  assert.ok(bytesOf(got.indices).equals(native.indices), `${what}: indices differ`);
  assert.ok(bytesOf(got.positions64).equals(native.positions), `${what}: positions differ in some bit`);
  assert.deepEqual(Array.from(got.positions.subarray(0, 3)), Array.from(Float32Array.from(got.positions64.subarray(0, 3))));
  return got;
}

// A Decoder fed `bytes` in chunks of the sizes `nextChunk()` gives, against the native
// StreamDecoder fed the whole file; the triangle count never decreases along the way.
async function expectSameStream(bytes, nextChunk, what) {
  const native = nativeDump(bytes, { stream: true });
  const dec = await api.createDecoder();
  try {
    let offset = 0, last = 0;
    while (offset < bytes.length && dec.error == null) {
      const size = Math.min(bytes.length - offset, Math.max(1, nextChunk()));
      const count = dec.feed(bytes.subarray(offset, offset + size));
      offset += size;
      if (dec.error == null) {
        assert.ok(count >= last, `${what}: the triangle count fell after ${offset} bytes`);
        assert.equal(dec.done, offset === bytes.length && native.json.done, `${what}: done after ${offset}`);
        last = count;
      }
    }
    if (native.json.code !== 'ok') {
      assert.equal(dec.error, native.json.message, `${what}: stream error message`);
      assert.equal(dec.errorCode, native.json.code, `${what}: stream error code`);
      return;
    }
    assert.equal(dec.error, null, `${what}: wasm stream error: ${dec.error}`);
    assert.equal(dec.done, native.json.done);
    assert.equal(dec.bytesReceived, bytes.length);
    assert.ok(bytesOf(dec.indices()).equals(native.indices), `${what}: streamed indices differ`);
    assert.ok(bytesOf(dec.positions64()).equals(native.positions), `${what}: streamed positions differ`);
    assert.ok(Buffer.from(dec.labels()).equals(native.labels), `${what}: labels differ`);
  } finally {
    dec.dispose();
  }
}

function oneByte() { return 1; }
function randomChunks(seed) {
  const r = random(seed);
  return () => 1 + Math.floor(r() * r() * 700);
}

const goldens = goldenFiles();
// Seeds that both decoders refuse: written with a sizing signal since retired.
const refused = new Map([
  ['ellipsoid_L02_combined_matched.swg', "sizing signal 'combined' (2) is no longer supported"],
]);

test('the committed .swg files decode bit for bit as natively', async () => {
  assert.ok(goldens.length >= 8, `only ${goldens.length} golden files`);
  for (const g of goldens) {
    const got = await expectSameWhole(g.bytes, g.name);
    if (refused.has(g.name)) {
      assert.equal(got, null, `${g.name}: refused`);
      assert.ok(nativeDump(g.bytes).json.message.endsWith(refused.get(g.name)), `${g.name}: message`);
      continue;
    }
    assert.ok(got && got.indices.length > 0, `${g.name}: decodes to triangles`);
  }
});

test('sharpening forced on and off agrees too', async () => {
  for (const g of goldens) {
    await expectSameWhole(g.bytes, `${g.name} sharpen on`, 'on');
    await expectSameWhole(g.bytes, `${g.name} sharpen off`, 'off');
  }
});

test('streamed one byte at a time and in random chunks: the same lists', async () => {
  for (const [i, g] of goldens.entries()) {
    await expectSameStream(g.bytes, oneByte, `${g.name} byte by byte`);
    await expectSameStream(g.bytes, randomChunks(17 + i), `${g.name} random chunks`);
  }
});

test('damaged files give the native errors', async () => {
  const r = random(4242);
  for (const g of goldens) {
    for (let k = 0; k < 12; ++k) {
      const cut = Math.floor(r() * g.bytes.length);
      await expectSameWhole(g.bytes.subarray(0, cut), `${g.name} cut at ${cut}`);
      const flipped = Buffer.from(g.bytes);
      const at = Math.floor(r() * flipped.length);
      flipped[at] ^= 1 << Math.floor(r() * 8);
      await expectSameWhole(flipped, `${g.name} bit flipped at ${at}`);
      await expectSameStream(flipped, randomChunks(k + 1), `${g.name} streamed, bit flipped at ${at}`);
    }
  }
  await expectSameWhole(Buffer.alloc(0), 'empty file');
  await expectSameWhole(Buffer.from('not a mesh file at all'), 'text');
});

test('a header that claims a huge file does not make memory grow', async () => {
  // The container's payload size (bytes 8..11) raised to 1 GiB: the decoder waits for bytes
  // that never come, and reserves only for what it has.
  const g = goldens.find((f) => f.name.startsWith('torus_L03'));
  const bytes = Buffer.from(g.bytes);
  bytes.writeUInt32LE(1 << 30, 8);
  await expectSameStream(bytes, randomChunks(5), 'payload size raised');
  await expectSameWhole(bytes, 'payload size raised');
  const heap = (await api.loadModule()).HEAPU8.length;
  assert.ok(heap < 64 << 20, `the module holds ${heap} bytes`);
});

test('generated meshes with holes and several components, both modes', async () => {
  for (const name of ['sphere_3holes.obj', 'two_spheres.obj', 'torus_g3.obj']) {
    const mesh = path.join(assetsDir, name);
    for (const args of [['--lossless'], ['--size', '1500'], ['--size', '1500', '--adapt', '1']]) {
      const bytes = encode(mesh, args);
      await expectSameWhole(bytes, `${name} ${args.join(' ')}`);
      await expectSameStream(bytes, randomChunks(bytes.length), `${name} ${args.join(' ')} streamed`);
    }
  }
});

test('every shared model, both modes', { skip: haveModels ? false : `shared models not found at '${modelsDir}'; set SWW_MODELS_DIR` }, async () => {
  const { readdirSync } = await import('node:fs');
  const models = readdirSync(modelsDir).filter((f) => /\.(obj|ply|off|stl)$/i.test(f)).sort();
  assert.ok(models.length > 0);
  const diagnostics = [];
  for (const model of models) {
    const mesh = path.join(modelsDir, model);
    for (const args of [['--lossless'], ['--size', '4000']]) {
      const bytes = encode(mesh, args);
      if (bytes == null) {
        diagnostics.push(`${model} ${args.join(' ')}: the native encoder refuses it, nothing to compare`);
        continue;
      }
      await expectSameWhole(bytes, `${model} ${args.join(' ')}`);
      await expectSameStream(bytes, randomChunks(model.length), `${model} ${args.join(' ')} streamed`);
    }
  }
  for (const line of diagnostics) console.log(`# ${line}`);
});
