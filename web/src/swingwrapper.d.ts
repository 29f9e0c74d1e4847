// Types of swingwrapper.js, SwingWrapper's .swg decoder in WebAssembly.

/** Face labels of Decoder.labels(): clers symbols, then 'first' and 'split'. */
export const LABELS: readonly ['C', 'L', 'E', 'R', 'S', 'M', 'first', 'split'];

export type Sharpen = 'auto' | 'on' | 'off';
export type Mode = '' | 'lossless' | 'swingwrapper' | 'parts';
export type Bytes = Uint8Array | ArrayBuffer | ArrayBufferView;

export interface ModuleOptions {
  /** The bytes of swingwrapper_decoder.wasm, to skip its download. */
  wasmBinary?: ArrayBuffer | Uint8Array;
  /** As emscripten's: where to fetch swingwrapper_decoder.wasm from. */
  locateFile?: (path: string, prefix: string) => string;
}

export interface DecoderOptions extends ModuleOptions {
  sharpen?: Sharpen;
}

/** Loads the module once; every decoder shares it. */
export function loadModule(options?: ModuleOptions): Promise<unknown>;

/** A stream decoder: feed() the bytes as they arrive. */
export class Decoder {
  /** Decodes as far as the bytes allow; the triangles complete so far. Errors are sticky. */
  feed(chunk: Bytes): number;
  readonly done: boolean;
  /** The decoder's message (the native decoder's text), null while fine. */
  readonly error: string | null;
  /** The error's StatusCode name ('truncated', 'corrupt data', ...), null while fine. */
  readonly errorCode: string | null;
  readonly mode: Mode;
  readonly bytesReceived: number;
  /** The file's size from its header, 0 until the header is in. */
  readonly totalBytes: number;
  /** The finished mesh's triangle count once known, 0 before. */
  readonly expectedTriangles: number;
  readonly vertexCount: number;
  readonly triangleCount: number;
  /** Positions as floats from vertex `first` on (a copy). */
  positions(first?: number): Float32Array;
  /** Positions as decoded, doubles bit for bit the native decoder's (a copy). */
  positions64(first?: number): Float64Array;
  /** Three indices per triangle from triangle `first` on (a copy). */
  indices(first?: number): Uint32Array;
  /** One label per triangle (indices into LABELS); empty for lossless files. */
  labels(first?: number): Uint8Array;
  /** Frees the decoder's memory in the module. */
  dispose(): void;
}

export function createDecoder(options?: DecoderOptions): Promise<Decoder>;

export interface DecodedMesh {
  mode: Mode;
  positions: Float32Array;
  positions64: Float64Array;
  indices: Uint32Array;
}

/** Decodes a whole file as `swingwrapper decode` does; throws an Error with `code` on damage. */
export function decode(bytes: Bytes, options?: DecoderOptions): Promise<DecodedMesh>;
