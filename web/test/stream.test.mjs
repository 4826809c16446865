// The example page in Debian's headless Chromium: it streams data/spot.obj's .mrm over http
// from 127.0.0.1 in small pieces and must refine the model checkpoint by checkpoint, ending on
// the file's last one, with the model visible on the canvas.
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { chromium } from 'playwright-core';
import { makeSample, requireInputs, serve, wasmDir, webDir } from './support.mjs';

const chromiumPath = process.env.MRMESH_CHROMIUM ?? '/usr/bin/chromium';
const background = [0x20, 0x24, 0x2b]; // the page's clear colour

let sample, server, context, profile;

before(async () => {
  requireInputs();
  sample = makeSample();
  // The server sends the file 200 bytes at a time and the page feeds 64-byte pieces, 20 ms apart.
  server = await serve({ '/web/': webDir, '/build-wasm/': wasmDir, '/sample/': sample.dir },
                       { trickle: { bytes: 200, ms: 10 } });
  profile = mkdtempSync(join(tmpdir(), 'mrmesh-chromium-'));
  // A fresh profile (playwright passes it as --user-data-dir); WebGL through SwiftShader.
  context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    viewport: { width: 480, height: 360 },
    args: [
      '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    ],
  });
});

after(async () => {
  await context?.close();
  await server?.close();
  sample?.remove();
  if (profile) rmSync(profile, { recursive: true, force: true });
});

test('the example page refines the streamed model checkpoint by checkpoint', { timeout: 90000 }, async () => {
  const page = await context.newPage();
  const logs = [];
  page.on('console', (message) => logs.push(`${message.type()}: ${message.text()}`));
  page.on('pageerror', (error) => logs.push(`pageerror: ${error.message}`));
  await page.goto(`${server.url}/web/example/index.html?src=/sample/spot.mrm&chunk=64&delay=20`);
  await page.waitForFunction(() => window.mrmeshDone || window.mrmeshError, null, { timeout: 60000 });
  const { progress, error } = await page.evaluate(() => ({ progress: window.mrmeshProgress, error: window.mrmeshError }));
  assert.equal(error, null, `page error: ${error}\n${logs.join('\n')}`);

  const table = sample.info.checkpoints;
  const last = table.length - 1;
  assert.ok(progress.length >= 3, `only ${progress.length} checkpoints displayed: ${JSON.stringify(progress)}`);
  for (let i = 1; i < progress.length; ++i) {
    const [a, b] = [progress[i - 1], progress[i]];
    assert.ok(b.checkpoint > a.checkpoint, `checkpoint ${b.checkpoint} after ${a.checkpoint}`);
    assert.ok(b.triangles > a.triangles, `checkpoint ${b.checkpoint}: ${b.triangles} triangles after ${a.triangles}`);
    assert.ok(b.errorBound < a.errorBound, `checkpoint ${b.checkpoint}: bound ${b.errorBound} after ${a.errorBound}`);
    assert.ok(b.bytes > a.bytes, `checkpoint ${b.checkpoint} displayed at ${b.bytes} bytes after ${a.bytes}`);
  }
  for (const shown of progress) {
    // Each displayed checkpoint is the file's, shown once its bytes were in.
    const entry = table[shown.checkpoint];
    assert.equal(shown.triangles, entry.faces, `checkpoint ${shown.checkpoint}'s triangles`);
    assert.equal(shown.errorBound, entry.error_bound, `checkpoint ${shown.checkpoint}'s bound`);
    assert.ok(shown.bytes >= entry.bytes, `checkpoint ${shown.checkpoint} shown at ${shown.bytes} < ${entry.bytes} bytes`);
    assert.ok(shown.bytes < entry.bytes + 64 || shown.checkpoint === 0,
              `checkpoint ${shown.checkpoint} shown late, at ${shown.bytes} bytes (its data ends at ${entry.bytes})`);
  }
  assert.equal(progress.at(-1).checkpoint, last, 'the last displayed checkpoint is the file\'s final one');
  assert.equal(progress.at(-1).triangles, table[last].faces);

  // The model covers part of the canvas: pixels that are not the clear colour.
  const covered = await page.evaluate((bg) => {
    const source = document.querySelector('canvas');
    const canvas = document.createElement('canvas');
    canvas.width = source.width;
    canvas.height = source.height;
    const context = canvas.getContext('2d');
    context.drawImage(source, 0, 0);
    const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
    let count = 0;
    for (let i = 0; i < pixels.length; i += 4)
      if (Math.abs(pixels[i] - bg[0]) + Math.abs(pixels[i + 1] - bg[1]) + Math.abs(pixels[i + 2] - bg[2]) > 24) ++count;
    return count / (pixels.length / 4);
  }, background);
  assert.ok(covered > 0.02 && covered < 0.95, `the model covers ${(100 * covered).toFixed(1)}% of the canvas`);
  if (process.env.MRMESH_SCREENSHOT) await page.screenshot({ path: process.env.MRMESH_SCREENSHOT });
  await page.close();
});
