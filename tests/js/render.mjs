// Renders glTF/GLB files with three.js in headless Chromium and counts the model's pixels.
//   node render.mjs --box L,R,B,T,NEAR,FAR --size W,H [--background R,G,B] [--out-dir DIR]
//                  [--chromium PATH] FILE...
// The camera is orthographic, at the origin, looking down -z: x in [L,R] and y in [B,T] fill the
// W x H image, z in [-FAR,-NEAR] is visible (three.js's OrthographicCamera). Every level of each
// file is rendered alone: the default scene (node 0), then each node that node 0's MSFT_lod lists.
// Prints {"webgl", "three", "subpixelBits", "chromium", "files": [{"file", "levels": [{"node", "name",
// "triangles", "sceneNodes", "pixels", "bbox", "channelRange"}]}]}; pixels counts the screenshot's
// pixels that differ from the background colour. --out-dir keeps the screenshots (FILE-level.png).
// Chromium is --chromium PATH, else Debian's /usr/bin/chromium; playwright never downloads one.
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));

function usage(msg) {
  console.error(`render.mjs: ${msg}\nusage: node render.mjs --box L,R,B,T,NEAR,FAR --size W,H ` +
                '[--background R,G,B] [--out-dir DIR] [--chromium PATH] FILE...');
  process.exit(2);
}

const numbers = (s, n, what) => {
  const v = (s ?? '').split(',').map(Number);
  if (v.length !== n || v.some((x) => !Number.isFinite(x))) usage(`${what} needs ${n} numbers`);
  return v;
};
const opts = { background: [51, 102, 204], chromium: '/usr/bin/chromium', files: [] };
for (let a = process.argv.slice(2); a.length;) {
  const k = a.shift();
  if (k === '--box') opts.box = numbers(a.shift(), 6, '--box');
  else if (k === '--size') opts.size = numbers(a.shift(), 2, '--size');
  else if (k === '--background') opts.background = numbers(a.shift(), 3, '--background');
  else if (k === '--out-dir') opts.outDir = a.shift();
  else if (k === '--chromium') opts.chromium = a.shift();
  else if (k.startsWith('--')) usage(`unknown option ${k}`);
  else opts.files.push(k);
}
if (!opts.box || !opts.size || opts.files.length === 0) usage('--box, --size and a file are required');
const [width, height] = opts.size;

// Serves the page, three.js from node_modules and the files to render, on 127.0.0.1 only.
const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript',
                '.wasm': 'application/wasm', '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json' };
const roots = { page: path.join(here, 'page'), three: path.join(here, 'node_modules', 'three') };
const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://127.0.0.1');
  const parts = url.pathname.split('/').filter(Boolean).map(decodeURIComponent);
  let file = null;
  if (parts[0] === 'files' && parts.length === 3) {
    file = opts.files[Number(parts[1])]; // /files/INDEX/NAME: the INDEX-th file on the command line
  } else if (roots[parts[0]] && !parts.includes('..')) {
    file = path.join(roots[parts[0]], ...parts.slice(1));
  }
  if (!file || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { 'Content-Type': types[path.extname(file)] ?? 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const origin = `http://127.0.0.1:${server.address().port}`;

// Flags: the headless set; --use-angle=swiftshader --enable-unsafe-swiftshader ask for
// WebGL on SwiftShader explicitly (Chromium falls back to it without them only through a
// deprecated automatic fallback).
const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'mrmesh-chromium-'));
const args = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
              '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
              '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];
let context;
const result = { files: [] };
// A hung page (say a loader that never settles) must not hold the test until ctest's timeout.
const watchdog = setTimeout(async () => {
  console.error('render.mjs: gave up after 100 s');
  await context?.close().catch(() => {});
  fs.rmSync(userDataDir, { recursive: true, force: true });
  process.exit(3);
}, 100000);
try {
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: opts.chromium,
    headless: true, args, viewport: { width, height }, deviceScaleFactor: 1,
  });
  result.chromium = context.browser()?.version() ?? '';
  const page = context.pages()[0] ?? (await context.newPage());
  const logs = [];
  page.on('console', (m) => logs.push(`${m.type()}: ${m.text()}`));
  page.on('pageerror', (e) => logs.push(`pageerror: ${e.message}`));
  page.on('response', (r) => { if (r.status() >= 400) logs.push(`error: HTTP ${r.status()} for ${r.url()}`); });
  await page.goto(`${origin}/page/index.html`);
  await page.waitForFunction(() => window.mrmeshReady === true, null, { timeout: 20000 })
    .catch((e) => { throw new Error(`page did not start: ${e.message}\n${logs.join('\n')}`); });
  Object.assign(result, await page.evaluate((o) => window.mrmesh.setup(o),
                                            { width, height, box: opts.box, background: opts.background }));
  const canvas = page.locator('#view');
  for (let f = 0; f < opts.files.length; ++f) {
    const file = opts.files[f];
    const url = `${origin}/files/${f}/${encodeURIComponent(path.basename(file))}`;
    const levels = await page.evaluate((u) => window.mrmesh.load(u), url)
      .catch((e) => { throw new Error(`${file}: three.js could not load it: ${e.message}\n${logs.join('\n')}`); });
    for (let i = 0; i < levels.length; ++i) {
      await page.evaluate((k) => window.mrmesh.show(k), i);
      const png = await canvas.screenshot({ type: 'png', animations: 'disabled', caret: 'initial', scale: 'css' });
      if (opts.outDir) {
        fs.mkdirSync(opts.outDir, { recursive: true });
        fs.writeFileSync(path.join(opts.outDir, `${path.basename(file)}-${i}.png`), png);
      }
      Object.assign(levels[i], await page.evaluate(([b, bg]) => window.mrmesh.countPixels(b, bg, 8),
                                                   [png.toString('base64'), opts.background]));
    }
    result.files.push({ file, levels });
  }
  if (logs.some((l) => l.startsWith('error') || l.startsWith('pageerror'))) result.log = logs;
} finally {
  clearTimeout(watchdog);
  await context?.close();
  server.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
process.stdout.write(JSON.stringify(result, null, 1) + '\n');
