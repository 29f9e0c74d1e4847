// A small PNG reader for the tests' screenshots: 8-bit RGB or RGBA, not interlaced (what
// Chromium writes), with node's zlib for the image data. Follows the PNG specification's
// chunk layout and its five row filters (W3C PNG, 2nd edition, sections 5, 9 and 11.2.2).
import { inflateSync } from 'node:zlib';

const kSignature = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);

// { width, height, channels (3 or 4), data: Uint8Array of width * height * channels }; throws
// on anything else.
export function readPng(buffer) {
  if (buffer.length < 8 || !buffer.subarray(0, 8).equals(kSignature)) throw new Error('not a PNG file');
  let at = 8, header = null;
  const idat = [];
  while (at + 12 <= buffer.length) {
    const length = buffer.readUInt32BE(at);
    const type = buffer.toString('latin1', at + 4, at + 8);
    if (at + 12 + length > buffer.length) throw new Error(`PNG chunk ${type} runs past the end`);
    const body = buffer.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') header = body;
    else if (type === 'IDAT') idat.push(body);
    else if (type === 'IEND') break;
    at += 12 + length;
  }
  if (header == null || header.length < 13) throw new Error('PNG without IHDR');
  const width = header.readUInt32BE(0), height = header.readUInt32BE(4);
  const [depth, colorType, , , interlace] = header.subarray(8, 13);
  if (depth !== 8 || (colorType !== 2 && colorType !== 6) || interlace !== 0) {
    throw new Error(`PNG with depth ${depth}, colour type ${colorType}, interlace ${interlace}: only 8-bit RGB(A), not interlaced`);
  }
  const channels = colorType === 6 ? 4 : 3;
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  if (raw.length < height * (stride + 1)) throw new Error(`PNG data holds ${raw.length} bytes, ${height * (stride + 1)} expected`);
  const data = new Uint8Array(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const row = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const out = y * stride, prev = out - stride;
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? data[out + x - channels] : 0;
      const b = y > 0 ? data[prev + x] : 0;
      const c = x >= channels && y > 0 ? data[prev + x - channels] : 0;
      let predicted;
      switch (filter) {
        case 0: predicted = 0; break;
        case 1: predicted = a; break;
        case 2: predicted = b; break;
        case 3: predicted = (a + b) >> 1; break;
        case 4: {
          const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
          predicted = pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
          break;
        }
        default: throw new Error(`PNG row ${y} has filter ${filter}`);
      }
      data[out + x] = (row[x] + predicted) & 0xff;
    }
  }
  return { width, height, channels, data };
}
