// Types of swingwrapper/three, the three.js loader of .swg files.
import { BufferGeometry, Loader, LoadingManager } from 'three';
import { ModuleOptions, Sharpen } from './swingwrapper.js';

export { LABELS } from './swingwrapper.js';

export interface SWGProgress {
  loaded: number;
  total: number;
  lengthComputable: boolean;
}

export interface ParseStreamOptions {
  /** The mesh decoded so far, after each chunk that completed triangles. */
  onPartial?: (geometry: BufferGeometry) => void;
  onProgress?: (event: SWGProgress) => void;
  /** The file's size, when known before its header is in. */
  total?: number;
}

export class SWGLoader extends Loader<BufferGeometry> {
  constructor(manager?: LoadingManager);
  sharpen: Sharpen;
  onPartial: ((geometry: BufferGeometry) => void) | null;
  moduleOptions: ModuleOptions;
  setSharpen(mode: Sharpen): this;
  setOnPartial(callback: ((geometry: BufferGeometry) => void) | null): this;
  setModuleOptions(options: ModuleOptions): this;
  load(url: string, onLoad?: (geometry: BufferGeometry) => void,
       onProgress?: (event: SWGProgress) => void, onError?: (error: unknown) => void): void;
  /** Decodes a whole file. */
  parse(data: ArrayBuffer | ArrayBufferView, onLoad?: (geometry: BufferGeometry) => void,
        onError?: (error: unknown) => void): Promise<BufferGeometry>;
  /** Decodes a stream of bytes as it arrives. */
  parseStream(stream: ReadableStream<Uint8Array>, options?: ParseStreamOptions): Promise<BufferGeometry>;
}
