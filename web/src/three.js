// swingwrapper/three: a three.js loader for .swg files over the WebAssembly decoder
// (swingwrapper.js). `three` is the package's peer dependency.
//
//   import { SWGLoader } from 'swingwrapper/three';
//   const loader = new SWGLoader().setOnPartial((geometry) => { mesh.geometry = geometry; });
//   mesh.geometry = await loader.loadAsync('bunny.swg');
//
// Geometries are indexed (a Float32 `position` attribute and a Uint32 index), without normals
// (flatShading needs none; geometry.computeVertexNormals() adds them). The final geometry holds
// the mesh `swingwrapper decode` writes, positions rounded to float; geometry.userData.mode is
// 'lossless', 'swingwrapper' or 'parts'.
//
// Progressive display: load() and parseStream() feed the stream decoder each chunk as it
// arrives, and after each chunk that completed triangles call onPartial(geometry) with the mesh
// decoded so far (its drawRange says how many indices are in use; userData.labels holds the
// clers label of each triangle, indices into LABELS). The partial geometry is one object while
// it has room and a new, larger one when it has not (the old one is disposed then), so set
// mesh.geometry on every call. Once the file is in, the decoder's last steps (lift, sharpening)
// move vertices and may rewrite triangles: the final geometry comes from onLoad or the promise,
// and the last partial one is disposed right after.
import { Box3, BufferAttribute, BufferGeometry, DynamicDrawUsage, Loader, Sphere } from 'three';
import { createDecoder, decode, LABELS } from './swingwrapper.js';

export { LABELS };

const kFirstVertices = 4096, kFirstTriangles = 8192;

// The mesh decoded so far, in buffers that double when full.
class PartialGeometry {
  constructor() {
    this.geometry = null;
    this.vertices = 0;
    this.triangles = 0;
    this.box = new Box3();
  }

  // New buffers of at least the given counts, holding what the old ones held.
  reserve(vertices, triangles) {
    const old = this.geometry;
    const oldV = old ? old.attributes.position.count : 0, oldT = old ? old.index.count / 3 : 0;
    if (vertices <= oldV && triangles <= oldT) return;
    let capV = Math.max(kFirstVertices, oldV), capT = Math.max(kFirstTriangles, oldT);
    while (capV < vertices) capV *= 2;
    while (capT < triangles) capT *= 2;
    const position = new BufferAttribute(new Float32Array(3 * capV), 3).setUsage(DynamicDrawUsage);
    const index = new BufferAttribute(new Uint32Array(3 * capT), 1).setUsage(DynamicDrawUsage);
    const labels = new Uint8Array(capT);
    if (old) {
      position.array.set(old.attributes.position.array.subarray(0, 3 * this.vertices));
      index.array.set(old.index.array.subarray(0, 3 * this.triangles));
      labels.set(old.userData.labels.subarray(0, this.triangles));
    }
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', position);
    geometry.setIndex(index);
    geometry.userData = { ...(old ? old.userData : {}), labels };
    if (old) old.dispose();
    this.geometry = geometry;
  }

  // Appends the decoder's new vertices and triangles.
  append(dec) {
    const nv = dec.vertexCount, nt = dec.triangleCount;
    this.reserve(nv, nt);
    const g = this.geometry, position = g.attributes.position;
    const added = dec.positions(this.vertices);
    position.array.set(added, 3 * this.vertices);
    for (let i = 0; i < added.length; i += 3) {
      this.box.expandByPoint({ x: added[i], y: added[i + 1], z: added[i + 2] });
    }
    position.clearUpdateRanges();
    position.addUpdateRange(3 * this.vertices, added.length);
    position.needsUpdate = true;
    const indices = dec.indices(this.triangles);
    g.index.array.set(indices, 3 * this.triangles);
    g.index.clearUpdateRanges();
    g.index.addUpdateRange(3 * this.triangles, indices.length);
    g.index.needsUpdate = true;
    g.userData.labels.set(dec.labels(this.triangles), this.triangles);
    this.vertices = nv;
    this.triangles = nt;
    g.userData.mode = dec.mode;
    g.userData.triangles = nt;
    g.setDrawRange(0, 3 * nt);
    // The bounds of what is in use (the buffers' spare room holds zeros).
    g.boundingBox = this.box.clone();
    g.boundingSphere = this.box.getBoundingSphere(new Sphere());
    return g;
  }

  dispose() {
    if (this.geometry) this.geometry.dispose();
    this.geometry = null;
  }
}

// The finished mesh as `swingwrapper decode` delivers it: the stream decoder's, without the
// vertices that only faces closing holes used.
function finalGeometry(positions, indices, labels, mode) {
  const nv = positions.length / 3;
  const used = new Int32Array(nv).fill(-1);
  for (let i = 0; i < indices.length; ++i) used[indices[i]] = 0;
  let kept = 0;
  for (let v = 0; v < nv; ++v) if (used[v] === 0) used[v] = kept++;
  let p = positions, t = indices;
  if (kept !== nv) {
    p = new Float32Array(3 * kept);
    for (let v = 0; v < nv; ++v) {
      if (used[v] >= 0) p.set(positions.subarray(3 * v, 3 * v + 3), 3 * used[v]);
    }
    t = new Uint32Array(indices.length);
    for (let i = 0; i < indices.length; ++i) t[i] = used[indices[i]];
  }
  return meshGeometry(p, t, { mode, labels, triangles: t.length / 3 });
}

function meshGeometry(positions, indices, userData) {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(positions, 3));
  geometry.setIndex(new BufferAttribute(indices, 1));
  geometry.userData = userData;
  return geometry;
}

function decoderError(dec) {
  const error = new Error(dec.error);
  error.code = dec.errorCode;
  return error;
}

export class SWGLoader extends Loader {
  constructor(manager) {
    super(manager);
    this.sharpen = 'auto';
    this.onPartial = null;
    this.moduleOptions = {};
  }

  // 'auto' (as the file says), 'on' or 'off'.
  setSharpen(mode) {
    this.sharpen = mode;
    return this;
  }

  // onPartial(geometry): the mesh decoded so far, after each chunk that completed triangles.
  setOnPartial(callback) {
    this.onPartial = callback;
    return this;
  }

  // The WebAssembly module's options (swingwrapper.js loadModule(): wasmBinary, locateFile).
  setModuleOptions(options) {
    this.moduleOptions = options;
    return this;
  }

  // Fetches `url` and decodes it as it arrives: onLoad(geometry), onProgress({ loaded, total,
  // lengthComputable }), onError(error), as three.js loaders do; loadAsync() is Loader's.
  load(url, onLoad, onProgress, onError) {
    if (this.path !== undefined && this.path !== '') url = this.path + url;
    url = this.manager.resolveURL(url);
    this.manager.itemStart(url);
    const request = new Request(url, {
      headers: new Headers(this.requestHeader),
      credentials: this.withCredentials ? 'include' : 'same-origin',
    });
    fetch(request).then((response) => {
      if (!response.ok) throw new Error(`${url}: HTTP ${response.status} ${response.statusText}`);
      const total = Number(response.headers.get('Content-Length')) || 0;
      return this.parseStream(response.body, { total, onProgress });
    }).then((geometry) => {
      if (onLoad) onLoad(geometry);
      this.manager.itemEnd(url);
    }).catch((e) => {
      if (onError) onError(e);
      else console.error(e);
      this.manager.itemError(url);
      this.manager.itemEnd(url);
    });
  }

  // Decodes a whole file (an ArrayBuffer or a typed array): a promise of the geometry; also
  // onLoad(geometry) and onError(error) when given. Errors carry the decoder's message and
  // `code` ('truncated', 'corrupt data', ...).
  parse(data, onLoad, onError) {
    const done = decode(data, { ...this.moduleOptions, sharpen: this.sharpen }).then(
      (mesh) => meshGeometry(mesh.positions, mesh.indices, { mode: mesh.mode, triangles: mesh.indices.length / 3 }));
    if (onLoad || onError) done.then(onLoad, onError ?? ((e) => console.error(e)));
    return done;
  }

  // Decodes a ReadableStream of bytes as it arrives, calling options.onPartial (default: the
  // loader's) with the mesh so far and options.onProgress({ loaded, total }); options.total:
  // the file's size when known (the header says it once in). A promise of the final geometry;
  // a stream that ends before the file does rejects with code 'truncated'.
  async parseStream(stream, options = {}) {
    const onPartial = options.onPartial ?? this.onPartial;
    const dec = await createDecoder({ ...this.moduleOptions, sharpen: this.sharpen });
    const partial = new PartialGeometry();
    const reader = stream.getReader();
    try {
      let loaded = 0;
      for (;;) {
        const { value, done } = await reader.read();
        if (done) break;
        const before = dec.triangleCount;
        dec.feed(value);
        loaded += value.byteLength;
        if (dec.error != null) throw decoderError(dec);
        if (options.onProgress) {
          const total = dec.totalBytes || options.total || 0;
          options.onProgress({ loaded, total, lengthComputable: total > 0 });
        }
        if (dec.done) break;
        if (onPartial && dec.triangleCount > before) onPartial(partial.append(dec));
      }
      if (!dec.done) {
        const error = new Error(`the stream ended after ${dec.bytesReceived} of ${dec.totalBytes || '?'} bytes`);
        error.code = 'truncated';
        throw error;
      }
      return finalGeometry(dec.positions(), dec.indices(0), dec.labels(0), dec.mode);
    } finally {
      reader.cancel().catch(() => {});
      dec.dispose();
      // After the caller has taken the final geometry.
      setTimeout(() => partial.dispose(), 0);
    }
  }
}
