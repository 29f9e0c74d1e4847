// The npm package (<build>/web/package) as a user gets it: `npm pack`, then `npm install` of
// the tarball into an empty folder, offline, and a script there that imports `swingwrapper`
// by name. Its decode() must give the native decoder's mesh for every committed .swg file.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

import { bytesOf, corpusDir, goldenFiles, nativeDump, required, scratch } from './support.mjs';

const packageDir = required('SWW_WEB_PACKAGE');
const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const npm = process.env.SWW_NPM || 'npm';

// The consumer's script: decodes each file and writes what it got.
const consumerScript = `
import { readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { decode } from 'swingwrapper';

const [corpus, out] = process.argv.slice(2);
const report = {};
for (const name of readdirSync(corpus).filter((f) => f.endsWith('.swg')).sort()) {
  const bytes = readFileSync(corpus + '/' + name);
  const entry = report[name] = {};
  try {
    const mesh = await decode(bytes);
    writeFileSync(out + '/' + name + '.pos64', mesh.positions64);
    writeFileSync(out + '/' + name + '.idx', mesh.indices);
    entry.mode = mesh.mode;
  } catch (e) {
    entry.error = e.message;
    entry.code = e.code;
  }
}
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
                   'swingwrapper_decoder.wasm', 'README.md', 'LICENSE']) {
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
    assert.ok(read(`${name}.pos64`).equals(native.positions), `${name}: decode() positions`);
    assert.ok(read(`${name}.idx`).equals(native.indices), `${name}: decode() indices`);
  }
});
