// web/mrmesh.js on the WebAssembly build, in node (no browser): decodes data/spot.obj's .mrm
// as the CLI does, fully and at a tolerance, fed whole and in small pieces.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { loadMrmeshModule, MrmeshDecoder, MrmeshError } from '../mrmesh.js';
import { makeSample, objCounts, requireInputs, runCli, wasmDir } from './support.mjs';

let sample, module;

before(async () => {
  requireInputs();
  sample = makeSample();
  module = await loadMrmeshModule({
    moduleUrl: new URL(`file://${join(wasmDir, 'mrmesh_decoder.js')}`),
    wasmBinary: readFileSync(join(wasmDir, 'mrmesh_decoder.wasm')),
  });
});

after(() => sample?.remove());

function fedDecoder(bytes, piece = bytes.length) {
  const decoder = new MrmeshDecoder(module);
  for (let offset = 0; offset < bytes.length; offset += piece) decoder.feed(bytes.subarray(offset, offset + piece));
  assert.equal(decoder.finish(), true);
  return decoder;
}

// The CLI's decode of the same file: its OBJ's counts.
function cliDecode(args) {
  const out = join(sample.dir, 'cli.obj');
  runCli(['decode', ...args, sample.path, out]);
  return objCounts(out);
}

function checkMesh(mesh, expected) {
  assert.equal(mesh.vertexCount, expected.vertices);
  assert.equal(mesh.triangleCount, expected.triangles);
  assert.ok(mesh.positions instanceof Float32Array && mesh.normals instanceof Float32Array);
  assert.ok(mesh.indices instanceof Uint32Array);
  assert.equal(mesh.positions.length, 3 * expected.vertices);
  assert.equal(mesh.normals.length, 3 * expected.vertices);
  assert.equal(mesh.indices.length, 3 * expected.triangles);
  assert.ok(mesh.indices.every((i) => i < expected.vertices), 'indices in range');
  const { box_min: min, box_max: max } = sample.info;
  const slack = 2 * mesh.errorBound;
  for (let i = 0; i < mesh.positions.length; ++i) {
    const v = mesh.positions[i];
    assert.ok(v >= min[i % 3] - slack && v <= max[i % 3] + slack, `coordinate ${i} = ${v} outside the box + 2·bound`);
  }
  for (let i = 0; i < mesh.normals.length; i += 3) {
    const length = Math.hypot(mesh.normals[i], mesh.normals[i + 1], mesh.normals[i + 2]);
    assert.ok(length === 0 || Math.abs(length - 1) < 1e-5, `normal ${i / 3} has length ${length}`);
  }
}

test('file info and the checkpoint table match mrmesh info --json', () => {
  const decoder = fedDecoder(sample.bytes);
  const info = decoder.fileInfo();
  const cli = sample.info;
  assert.equal(info.formatVersion, cli.format_version);
  assert.equal(info.levels, cli.levels);
  assert.equal(info.wavelet, cli.wavelet);
  assert.equal(info.baseVertices, cli.base_vertices);
  assert.equal(info.baseFaces, cli.base_faces);
  assert.equal(info.coefficients, cli.coefficients);
  assert.equal(info.checkpoints, cli.checkpoints.length);
  assert.equal(info.reachedCheckpoint, cli.checkpoints.length - 1);
  assert.equal(info.complete, true);
  assert.equal(info.bytesReceived, sample.bytes.length);
  assert.deepEqual([info.eps1, info.eps2], [cli.eps1, cli.eps2]);
  cli.checkpoints.forEach((entry, i) => {
    const c = decoder.checkpoint(i);
    assert.deepEqual(
      [c.endOffset, c.coefficients, c.faces, c.vertices, c.level, c.reached, c.errorBound],
      [entry.bytes, entry.coefficients, entry.faces, entry.vertices, entry.level, true, entry.error_bound],
      `checkpoint ${i}`);
  });
  decoder.destroy();
});

test('the whole file decodes to the counts of mrmesh decode', () => {
  const expected = cliDecode([]);
  for (const piece of [sample.bytes.length, 7]) {
    const decoder = fedDecoder(sample.bytes, piece);
    const mesh = decoder.decode();
    checkMesh(mesh, expected);
    const last = sample.info.checkpoints.at(-1);
    assert.equal(mesh.checkpoint, sample.info.checkpoints.length - 1);
    assert.equal(mesh.errorBound, last.error_bound);
    decoder.destroy();
  }
});

test('a tolerance decodes to the counts of mrmesh decode --tolerance', () => {
  const tolerance = 0.05;
  const expected = cliDecode(['--tolerance', String(tolerance)]);
  const decoder = fedDecoder(sample.bytes);
  const mesh = decoder.decode({ mode: 'tolerance', tolerance });
  checkMesh(mesh, expected);
  assert.ok(mesh.errorBound <= tolerance);
  const first = sample.info.checkpoints.findIndex((c) => c.error_bound <= tolerance);
  assert.ok(first > 0 && first < sample.info.checkpoints.length - 1, 'the tolerance picks an inner checkpoint');
  assert.equal(mesh.checkpoint, first);
  decoder.destroy();
});

test('a prefix reaches its checkpoints as the bytes arrive, and each decodes', () => {
  const decoder = new MrmeshDecoder(module);
  const table = sample.info.checkpoints;
  let ready = false;
  for (let offset = 0; offset < sample.bytes.length; offset += 50) {
    const end = Math.min(offset + 50, sample.bytes.length);
    ready = decoder.feed(sample.bytes.subarray(offset, end));
    assert.equal(ready, end >= table[0].bytes, `table known at ${end} bytes`);
    if (!ready) {
      assert.equal(decoder.fileInfo(), null);
      continue;
    }
    const reached = decoder.fileInfo().reachedCheckpoint;
    const expected = table.findLastIndex((c) => c.bytes <= end);
    assert.equal(reached, expected, `reached checkpoint at ${end} bytes`);
    const mesh = decoder.decode({ mode: 'checkpoint', checkpoint: reached });
    assert.equal(mesh.triangleCount, table[reached].faces);
    assert.equal(mesh.vertexCount, table[reached].vertices);
    if (reached + 1 < table.length)
      assert.throws(() => decoder.decode({ mode: 'checkpoint', checkpoint: reached + 1 }),
                    (e) => e instanceof MrmeshError && e.result === 'MRM_ERROR_BAD_REQUEST');
  }
  assert.ok(ready);
  decoder.destroy();
});

test('errors are thrown as MrmeshError with the result name and the decoder message', () => {
  const decoder = new MrmeshDecoder(module);
  const bad = Uint8Array.from(sample.bytes);
  bad[0] ^= 0xff; // the signature
  assert.throws(() => decoder.feed(bad), (e) => {
    assert.ok(e instanceof MrmeshError && e instanceof Error);
    assert.equal(e.result, 'MRM_ERROR_BAD_SIGNATURE');
    assert.equal(e.code, -1);
    assert.ok(e.decoderMessage.length > 0, 'a message from the decoder');
    assert.ok(e.message.startsWith('MRM_ERROR_BAD_SIGNATURE: '));
    return true;
  });
  // Sticky: the stream stays damaged.
  assert.throws(() => decoder.feed(sample.bytes), (e) => e.result === 'MRM_ERROR_BAD_SIGNATURE');
  decoder.destroy();
  decoder.destroy(); // twice is harmless

  const corrupt = Uint8Array.from(sample.bytes);
  corrupt[sample.info.checkpoints[1].bytes - 10] ^= 0x01; // inside the first segment
  const second = new MrmeshDecoder(module);
  const head = sample.info.checkpoints[0].bytes;
  assert.equal(second.feed(corrupt.subarray(0, head)), true);
  assert.equal(second.fileInfo().reachedCheckpoint, 0);
  const checksum = (e) => e instanceof MrmeshError && e.result === 'MRM_ERROR_CHECKSUM';
  assert.throws(() => second.feed(corrupt.subarray(head)), checksum);
  // Sticky in the wrapper too: every later call gives the same error.
  assert.throws(() => second.fileInfo(), checksum);
  assert.throws(() => second.checkpoint(0), checksum);
  assert.throws(() => second.decode({ mode: 'checkpoint', checkpoint: 0 }), checksum);
  assert.throws(() => second.finish(), checksum);
  second.destroy();
});

test('the decoder options reach the C API: memory limit and face limit', () => {
  const run = (options) => {
    const decoder = new MrmeshDecoder(module, options);
    try {
      decoder.feed(sample.bytes);
      decoder.finish();
      return decoder.decode();
    } finally {
      decoder.destroy();
    }
  };
  assert.equal(run({}).triangleCount, sample.info.checkpoints.at(-1).faces);
  assert.throws(() => run({ memoryLimit: 20000 }), (e) => e instanceof MrmeshError && e.result === 'MRM_ERROR_OUT_OF_MEMORY');
  // The finest level is K^5 of 52 base faces.
  assert.throws(() => run({ maxFaces: 100 }), (e) => e instanceof MrmeshError && e.result === 'MRM_ERROR_LIMIT');
});

test('a geomorph blends from the coarse surface to the fine mesh', () => {
  const decoder = fedDecoder(sample.bytes);
  const last = sample.info.checkpoints.length - 1;
  const fine = decoder.decodeMorph(1, last);
  checkMesh(fine, cliDecode([]));
  const [at0, at1, half] = [0, 1, 0.5].map((t) => decoder.morphPositions(t));
  assert.deepEqual(at1, fine.positions, 't = 1 is the fine mesh');
  let moved = 0;
  for (let i = 0; i < at0.length; ++i) {
    moved = Math.max(moved, Math.abs(at1[i] - at0[i]));
    const mid = (at0[i] + at1[i]) / 2;
    assert.ok(Math.abs(half[i] - mid) <= 1e-6 * (1 + Math.abs(mid)), `coordinate ${i} at t = 0.5`);
  }
  // Spec §12: at every parameter point each checkpoint is within δ_k < its bound of the remesh
  // ρ^J, so the two surfaces at one point differ by less than the sum (plus binary32 rounding).
  const bounds = sample.info.checkpoints[1].error_bound + sample.info.checkpoints[last].error_bound;
  assert.ok(moved > 0 && moved <= bounds + 1e-6, `vertices move ${moved} (bounds ${bounds})`);
  decoder.destroy();
});
