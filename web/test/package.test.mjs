// The npm package (<build>/web/package) as a user gets it: `npm pack`, then `npm install` of
// the tarball into an empty folder, offline, and a script there that imports `swingwrapper`
// and `swingwrapper/three` by name (three from web/node_modules, the peer dependency). Its
// decode() and its SWGLoader's parse(), parseStream() and loadAsync() (over HTTP) must give the
// native decoder's mesh for every committed .swg file, the partial triangle counts of
// parseStream() never falling.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, symlinkSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

import { bytesOf, corpusDir, goldenFiles, nativeDump, required, scratch } from './support.mjs';

const packageDir = required('SWW_WEB_PACKAGE');
const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const npm = process.env.SWW_NPM || 'npm';

// The consumer's script: decodes each file three ways and writes what it got.
const consumerScript = `
import { readFileSync, readdirSync, writeFileSync } from 'node:fs';
import http from 'node:http';
import { decode } from 'swingwrapper';
import { SWGLoader } from 'swingwrapper/three';

const [corpus, out] = process.argv.slice(2);
const report = {};
const loader = new SWGLoader();
for (const name of readdirSync(corpus).filter((f) => f.endsWith('.swg')).sort()) {
  const bytes = readFileSync(corpus + '/' + name);
  const entry = report[name] = {};
  try {
    const mesh = await decode(bytes);
    writeFileSync(out + '/' + name + '.pos64', mesh.positions64);
    writeFileSync(out + '/' + name + '.idx', mesh.indices);
    const g = await loader.parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length));
    writeFileSync(out + '/' + name + '.parse.pos', g.attributes.position.array);
    writeFileSync(out + '/' + name + '.parse.idx', g.index.array);
    const partials = [];
    const stream = new ReadableStream({
      start(c) { for (let at = 0; at < bytes.length; at += 64) c.enqueue(bytes.subarray(at, at + 64)); c.close(); },
    });
    const s = await loader.parseStream(stream, { onPartial: (p) => partials.push(p.drawRange.count / 3) });
    writeFileSync(out + '/' + name + '.stream.pos', s.attributes.position.array);
    writeFileSync(out + '/' + name + '.stream.idx', s.index.array);
    entry.partials = partials;
    entry.mode = mesh.mode;
  } catch (e) {
    entry.error = e.message;
    entry.code = e.code;
  }
}
// load() and loadAsync() over HTTP, as a page would: each corpus file served once.
const server = http.createServer((req, res) => {
  const name = decodeURIComponent(req.url.slice(1));
  try {
    const body = readFileSync(corpus + '/' + name);
    res.writeHead(200, { 'Content-Type': 'application/octet-stream', 'Content-Length': body.length });
    res.end(body);
  } catch {
    res.writeHead(404);
    res.end();
  }
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
loader.setPath('http://127.0.0.1:' + server.address().port + '/');
for (const name of Object.keys(report).filter((n) => !report[n].error)) {
  const progress = [];
  const g = await loader.loadAsync(encodeURIComponent(name), (e) => progress.push(e.loaded));
  writeFileSync(out + '/' + name + '.load.idx', g.index.array);
  report[name].progress = progress;
}
const missing = await new Promise((resolve) => loader.load('missing.swg', () => resolve('loaded'), undefined, (e) => resolve(e.message)));
report['missing.swg'] = { error: missing };
server.close();
writeFileSync(out + '/report.json', JSON.stringify(report));
`;

function pack() {
  const json = execFileSync(npm, ['pack', '--json', '--pack-destination', scratch], { cwd: packageDir });
  const [info] = JSON.parse(json);
  return { tarball: path.join(scratch, info.filename), info };
}

test('npm pack, install offline into an empty folder, import by name: the native meshes', () => {
  const { tarball, info } = pack();
  const files = info.files.map((f) => f.path).sort();
  console.log(`${info.filename}: ${info.size} B packed (gzip), ${info.unpackedSize} B unpacked, files ${files.join(' ')}`);
  assert.ok(info.size < 150 * 1024, `the package is ${info.size} B gzipped`);
  for (const f of ['package.json', 'swingwrapper.js', 'swingwrapper.d.ts', 'swingwrapper_decoder.mjs',
                   'swingwrapper_decoder.wasm', 'three.js', 'three.d.ts', 'README.md', 'LICENSE']) {
    assert.ok(files.includes(f), `the package lacks ${f}`);
  }
  const manifest = JSON.parse(readFileSync(path.join(packageDir, 'package.json'), 'utf8'));
  const cmake = readFileSync(path.join(web, '../CMakeLists.txt'), 'utf8');
  assert.match(cmake, new RegExp(`project\\(SwingWrapper VERSION ${manifest.version.replaceAll('.', '\\.')} `));

  const consumer = path.join(scratch, 'consumer');
  mkdirSync(consumer);
  writeFileSync(path.join(consumer, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  execFileSync(npm, ['install', tarball, '--offline', '--no-audit', '--no-fund', '--ignore-scripts'], { cwd: consumer, stdio: 'inherit' });
  assert.ok(existsSync(path.join(consumer, 'node_modules/swingwrapper/swingwrapper_decoder.wasm')));
  assert.ok(!existsSync(path.join(consumer, 'node_modules/three')), 'three is a peer: not installed');
  symlinkSync(path.join(web, 'node_modules/three'), path.join(consumer, 'node_modules/three'), 'dir');
  writeFileSync(path.join(consumer, 'check.mjs'), consumerScript);
  const out = path.join(scratch, 'out');
  mkdirSync(out);
  execFileSync(process.execPath, ['check.mjs', corpusDir, out], { cwd: consumer, stdio: 'inherit' });

  const report = JSON.parse(readFileSync(path.join(out, 'report.json'), 'utf8'));
  const read = (name) => readFileSync(path.join(out, name));
  for (const { name, bytes } of goldenFiles()) {
    const native = nativeDump(bytes);
    const got = report[name];
    if (native.json.code !== 'ok') {
      assert.equal(got.error, native.json.message, `${name}: error message`);
      continue;
    }
    assert.equal(got.error, undefined, `${name}: ${got.error}`);
    const float32 = bytesOf(Float32Array.from(new Float64Array(native.positions.buffer.slice(native.positions.byteOffset, native.positions.byteOffset + native.positions.length))));
    assert.ok(read(`${name}.pos64`).equals(native.positions), `${name}: decode() positions`);
    assert.ok(read(`${name}.idx`).equals(native.indices), `${name}: decode() indices`);
    assert.ok(read(`${name}.parse.pos`).equals(float32), `${name}: parse() positions`);
    assert.ok(read(`${name}.parse.idx`).equals(native.indices), `${name}: parse() indices`);
    assert.ok(read(`${name}.stream.pos`).equals(float32), `${name}: parseStream() positions`);
    assert.ok(read(`${name}.stream.idx`).equals(native.indices), `${name}: parseStream() indices`);
    assert.ok(read(`${name}.load.idx`).equals(native.indices), `${name}: loadAsync() indices`);
    assert.equal(got.progress.at(-1), bytes.length, `${name}: the last progress event`);
    const p = got.partials;
    for (let i = 1; i < p.length; ++i) assert.ok(p[i] > p[i - 1], `${name}: partial counts ${p.join(',')}`);
    if (p.length) assert.ok(p[p.length - 1] <= 1.5 * native.json.triangles + 16, `${name}: partials ${p.join(',')}`);
  }
  assert.match(report['missing.swg'].error, /missing\.swg: HTTP 404/);
  const streamed = Object.values(report).filter((r) => r.partials?.length > 1).length;
  assert.ok(streamed >= 3, `only ${streamed} files gave more than one partial geometry`);
});
