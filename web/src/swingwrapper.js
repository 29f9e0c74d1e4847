// SwingWrapper's decoder for browsers and Node: an ES module over the WebAssembly build of the
// C++ stream decoder (web/src/decoder_api.cpp). See "In the browser" in README.md.
//
//   const dec = await createDecoder();
//   for await (const chunk of stream) dec.feed(chunk);   // -> triangles complete so far
//   if (dec.error) throw new Error(dec.error);
//   const mesh = { positions: dec.positions(), indices: dec.indices() };
//   dec.dispose();
//
// positions(), positions64(), indices() and labels() return copies (typed arrays that stay
// valid whatever the decoder does next); the module's memory grows as the mesh does, which
// would detach any view into it.
import createSwingWrapperModule from './swingwrapper_decoder.mjs';

const kModes = ['', 'lossless', 'swingwrapper', 'parts'];
const kSharpen = { auto: 0, on: 1, off: 2 };
// Face labels (Decoder.labels()): the clers symbol of each triangle, then two labels of the
// decoder's own: a component's first triangle, and a part of a triangle the sharpener split.
export const LABELS = ['C', 'L', 'E', 'R', 'S', 'M', 'first', 'split'];

let modulePromise = null;

// The wasm bytes where no loader of the platform can fetch them itself: Node reads the file
// next to this module (its fetch() does not take file paths).
async function nodeWasmBinary() {
  const { readFile } = await import('node:fs/promises');
  return readFile(new URL('./swingwrapper_decoder.wasm', import.meta.url));
}

function isNode() {
  return typeof process === 'object' && process.versions != null && process.versions.node != null;
}

// One instance of the module serves every decoder. `options.wasmBinary` (bytes of
// swingwrapper_decoder.wasm) skips the download; `options.locateFile` as in emscripten.
export function loadModule(options = {}) {
  if (modulePromise == null) {
    modulePromise = (async () => {
      const args = {};
      if (options.wasmBinary != null) args.wasmBinary = options.wasmBinary;
      else if (isNode()) args.wasmBinary = await nodeWasmBinary();
      if (options.locateFile != null) args.locateFile = options.locateFile;
      return createSwingWrapperModule(args);
    })();
    modulePromise.catch(() => { modulePromise = null; });
  }
  return modulePromise;
}

function toBytes(chunk) {
  if (chunk instanceof Uint8Array) return chunk;
  if (chunk instanceof ArrayBuffer) return new Uint8Array(chunk);
  if (ArrayBuffer.isView(chunk)) return new Uint8Array(chunk.buffer, chunk.byteOffset, chunk.byteLength);
  throw new TypeError('feed() takes a Uint8Array, an ArrayBuffer or another ArrayBuffer view');
}

export class Decoder {
  constructor(module, handle) {
    this._m = module;
    this._h = handle;
    this._error = null;
    this._errorCode = null;
  }

  // Appends bytes and decodes as far as they allow; returns how many triangles are complete.
  // Errors are sticky: `error` holds the decoder's message (the same text as the native
  // decoder's), and later calls change nothing.
  feed(chunk) {
    this._check();
    const bytes = toBytes(chunk);
    if (this._error == null && bytes.length > 0) {
      try {
        const ptr = this._m._sww_decoder_input(this._h, bytes.length);
        this._m.HEAPU8.set(bytes, ptr);
        if (this._m._sww_decoder_feed(this._h, bytes.length) !== 0) {
          this._error = this._m.UTF8ToString(this._m._sww_decoder_error(this._h));
          this._errorCode = this._m.UTF8ToString(this._m._sww_decoder_error_code(this._h));
        }
      } catch (e) {
        // The module aborted (out of memory): it is unusable from here on.
        this._error = `decoder aborted: ${e.message ?? e}`;
        this._errorCode = 'aborted';
        modulePromise = null;
        this._h = 0;
        return 0;
      }
    }
    return this.triangleCount;
  }

  get done() { return this._h !== 0 && this._m._sww_decoder_done(this._h) === 1; }
  get error() { return this._error; }
  // The error's StatusCode name ('truncated', 'corrupt data', ...), null while fine.
  get errorCode() { return this._errorCode; }
  // 'lossless' or 'swingwrapper' once the header is in, '' before.
  get mode() { return this._h ? kModes[this._m._sww_decoder_mode(this._h)] : ''; }
  get bytesReceived() { return this._h ? this._m._sww_decoder_bytes_received(this._h) : 0; }
  // The file's size from its header, 0 until the header is in.
  get totalBytes() { return this._h ? this._m._sww_decoder_total_bytes(this._h) : 0; }
  // The finished mesh's triangle count once known, 0 before (a SwingWrapper file with holes or
  // sharpening knows it only once done).
  get expectedTriangles() { return this._h ? this._m._sww_decoder_expected_triangles(this._h) : 0; }
  get vertexCount() { return this._h ? this._m._sww_decoder_num_vertices(this._h) : 0; }
  get triangleCount() { return this._h ? this._m._sww_decoder_num_triangles(this._h) : 0; }

  // Vertex positions as 32-bit floats (x, y, z per vertex), the form WebGL takes, from vertex
  // `first` on (while streaming, vertices already decoded keep their positions until done).
  positions(first = 0) { return Float32Array.from(this._positionsView().subarray(3 * first)); }
  // Vertex positions exactly as decoded (doubles), bit for bit the native decoder's.
  positions64(first = 0) { return this._positionsView().slice(3 * first); }
  // The decoder's positions in the module's memory: valid until its next call.
  _positionsView() {
    this._check();
    const n = 3 * this.vertexCount;
    if (n === 0) return new Float64Array(0);
    return new Float64Array(this._m.HEAPF64.buffer, this._m._sww_decoder_positions(this._h), n);
  }
  // Three vertex indices per triangle, from triangle `first` on (to append to what a caller
  // already has while streaming). Once a sharpened file is done its triangles are rewritten:
  // read them again from 0.
  indices(first = 0) {
    this._check();
    const count = this.triangleCount;
    if (first >= count) return new Uint32Array(0);
    const ptr = this._m._sww_decoder_indices(this._h);
    return new Uint32Array(this._m.HEAPU32.buffer, ptr + 12 * first, 3 * (count - first)).slice();
  }
  // One label per triangle (indices into LABELS); empty for lossless files.
  labels(first = 0) {
    this._check();
    const count = this._m._sww_decoder_num_labels(this._h);
    if (first >= count) return new Uint8Array(0);
    const ptr = this._m._sww_decoder_labels(this._h);
    return this._m.HEAPU8.slice(ptr + first, ptr + count);
  }

  // Frees the decoder's memory in the module; the object is unusable afterwards.
  dispose() {
    if (this._h) this._m._sww_decoder_destroy(this._h);
    this._h = 0;
  }

  _check() {
    if (!this._h && this._errorCode !== 'aborted') throw new Error('decoder used after dispose()');
  }
}

// A decoder; options.sharpen: 'auto' (as the file says), 'on' or 'off'; the module options of
// loadModule().
export async function createDecoder(options = {}) {
  const sharpen = kSharpen[options.sharpen ?? 'auto'];
  if (sharpen === undefined) throw new RangeError(`sharpen must be auto, on or off, got ${options.sharpen}`);
  const module = await loadModule(options);
  return new Decoder(module, module._sww_decoder_create(sharpen));
}

// Decodes a whole file as `swingwrapper decode` does (the mesh without the vertices of faces
// that close holes): { mode, positions, positions64, indices }. Throws an Error with the
// decoder's message (and its `code`) when the file is damaged or incomplete.
export async function decode(bytes, options = {}) {
  const sharpen = kSharpen[options.sharpen ?? 'auto'];
  if (sharpen === undefined) throw new RangeError(`sharpen must be auto, on or off, got ${options.sharpen}`);
  const m = await loadModule(options);
  const data = toBytes(bytes);
  const ptr = m._malloc(Math.max(1, data.length));
  let mesh = 0;
  try {
    m.HEAPU8.set(data, ptr);
    mesh = m._sww_decode(sharpen, ptr, data.length);
    m._free(ptr);
    if (m._sww_mesh_status(mesh) !== 0) {
      const error = new Error(m.UTF8ToString(m._sww_mesh_error(mesh)));
      error.code = m.UTF8ToString(m._sww_mesh_error_code(mesh));
      throw error;
    }
    const nv = 3 * m._sww_mesh_num_vertices(mesh), nt = 3 * m._sww_mesh_num_triangles(mesh);
    const positions64 = nv ? new Float64Array(m.HEAPF64.buffer, m._sww_mesh_positions(mesh), nv).slice()
                           : new Float64Array(0);
    const indices = nt ? new Uint32Array(m.HEAPU32.buffer, m._sww_mesh_indices(mesh), nt).slice()
                       : new Uint32Array(0);
    return { mode: kModes[m._sww_mesh_mode(mesh)], positions: Float32Array.from(positions64), positions64, indices };
  } catch (e) {
    if (e instanceof WebAssembly.RuntimeError) modulePromise = null;
    throw e;
  } finally {
    if (mesh) m._sww_mesh_destroy(mesh);
  }
}
