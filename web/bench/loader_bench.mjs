// The three.js loader's cost in the browser: serves web/demo/bench.html with the npm package
// folder as /dist/ and a .swg, opens it in headless Chromium driven over the DevTools protocol
// (--remote-debugging-pipe; real time, unlike the demo test's virtual time), and prints the
// medians and minima of SWGLoader.parse() and of the module's decode() alone.
// Usage: node web/bench/loader_bench.mjs BUILD_DIR FILE.swg [RUNS]
import { spawn } from 'node:child_process';
import { copyFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const [build, file, runs = '30'] = process.argv.slice(2);
if (!build || !file) {
  console.error('usage: node web/bench/loader_bench.mjs BUILD_DIR FILE.swg [RUNS]');
  process.exit(2);
}
const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const scratch = mkdtempSync(path.join(tmpdir(), 'sww-bench-'));
copyFileSync(file, path.join(scratch, 'model.swg'));

const server = spawn('python3', [path.join(web, 'demo/serve.py'), path.join(build, 'web/package'), scratch, '0'],
  { stdio: ['ignore', 'pipe', 'ignore'] });
const base = await new Promise((resolve) => {
  let text = '';
  server.stdout.on('data', (c) => { text += c; const m = /serving (http:\S+)/.exec(text); if (m) resolve(m[1]); });
});

// Chromium with the protocol on fds 3 (commands) and 4 (answers), NUL-separated JSON.
const chromium = spawn(process.env.SWW_CHROMIUM || 'chromium', [
  '--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--remote-debugging-pipe',
  `--user-data-dir=${path.join(scratch, 'profile')}`, 'about:blank',
], { stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'] });
let nextId = 1, pending = new Map(), buffer = '';
chromium.stdio[4].on('data', (chunk) => {
  buffer += chunk;
  let end;
  while ((end = buffer.indexOf('\0')) >= 0) {
    const message = JSON.parse(buffer.slice(0, end));
    buffer = buffer.slice(end + 1);
    if (message.id && pending.has(message.id)) {
      pending.get(message.id)(message);
      pending.delete(message.id);
    }
  }
});
function send(method, params = {}, sessionId = undefined) {
  const id = nextId++;
  chromium.stdio[3].write(JSON.stringify({ id, method, params, sessionId }) + '\0');
  return new Promise((resolve) => pending.set(id, resolve));
}

try {
  const { result: { targetId } } = await send('Target.createTarget', { url: `${base}bench.html?file=/models/model.swg&runs=${runs}` });
  const { result: { sessionId } } = await send('Target.attachToTarget', { targetId, flatten: true });
  let state = 'loading', value = null;
  for (let i = 0; i < 600 && state === 'loading'; ++i) {
    await new Promise((r) => setTimeout(r, 200));
    const answer = await send('Runtime.evaluate', { expression: 'JSON.stringify(document.body ? document.body.dataset : {})', returnByValue: true }, sessionId);
    const data = JSON.parse(answer.result?.result?.value ?? '{}');
    state = data.state ?? 'loading';
    value = data.result ?? null;
  }
  if (state !== 'done') throw new Error(`the page ended in state ${state}`);
  const r = JSON.parse(value);
  console.log(`${path.basename(file)}: ${r.bytes} B, ${r.triangles} triangles, ${r.runs} runs: ` +
              `median: module decode() ${r.module_ms.toFixed(2)} ms, SWGLoader.parse() ${r.loader_ms.toFixed(2)} ms (${r.ratio.toFixed(3)}x); ` +
              `min: ${r.module_min_ms.toFixed(2)} ms, ${r.loader_min_ms.toFixed(2)} ms (${r.min_ratio.toFixed(3)}x)`);
} finally {
  const exited = new Promise((resolve) => chromium.once('exit', resolve));
  chromium.kill();
  server.kill();
  await exited;
  rmSync(scratch, { recursive: true, force: true, maxRetries: 3 });
}
