// mrmesh's decoder in JavaScript: a thin wrapper over the C API (codec/decode/mrmesh_decoder.h)
// compiled to WebAssembly by scripts/build-wasm.sh (build-wasm/mrmesh_decoder.js + .wasm).
//
//   const module = await loadMrmeshModule({ moduleUrl: '.../mrmesh_decoder.js' });
//   const decoder = new MrmeshDecoder(module);
//   for await (const chunk of stream) if (decoder.feed(chunk)) { ...decoder.fileInfo()... }
//   const mesh = decoder.decode({ mode: 'checkpoint', checkpoint: 3 });
//   decoder.destroy();
//
// A damaged stream's error is sticky: once feed() or finish() threw it, every later call
// throws it again. Failures of the C API are thrown as MrmeshError, which carries the result's name
// (error.result, e.g. "MRM_ERROR_CHECKSUM"), its value (error.code) and the decoder's message.
// Struct offsets below are those of wasm32; web/wasm/abi_check.c asserts them at build time.

const RESULT_OK = 0;
const RESULT_NEED_MORE_DATA = 1;

const LOD_MODES = { complete: 0, checkpoint: 1, tolerance: 2, faces: 3, bytes: 4, level: 5 };

export class MrmeshError extends Error {
  constructor(code, result, message) {
    super(message ? `${result}: ${message}` : result);
    this.name = 'MrmeshError';
    this.code = code; // the mrm_result value
    this.result = result; // its name, from mrm_result_name
    this.decoderMessage = message; // mrm_decoder_message ("" when the call gave none)
  }
}

// Loads and instantiates the WebAssembly module. moduleUrl: the URL of mrmesh_decoder.js
// (the .wasm is looked up beside it); or factory: its default export, already imported.
// wasmBinary: the .wasm bytes, for node, where the module cannot fetch them itself.
export async function loadMrmeshModule({ moduleUrl, factory, wasmBinary, locateFile } = {}) {
  if (!factory) {
    if (!moduleUrl) throw new Error('loadMrmeshModule: give moduleUrl or factory');
    factory = (await import(String(moduleUrl))).default;
  }
  const options = {};
  if (wasmBinary) options.wasmBinary = wasmBinary;
  if (locateFile) options.locateFile = locateFile;
  return factory(options);
}

// A 64-bit unsigned field as a Number (exact below 2^53, which every count here is).
function readU64(m, address) {
  return m.HEAPU32[address >>> 2] + m.HEAPU32[(address >>> 2) + 1] * 4294967296;
}

function writeU64(m, address, value) {
  const v = Math.max(0, Math.floor(Number(value) || 0));
  m.HEAPU32[address >>> 2] = v % 4294967296;
  m.HEAPU32[(address >>> 2) + 1] = Math.floor(v / 4294967296);
}

// One scratch block per decoder for the structs passed by pointer (the largest, mrm_file_info,
// is 112 bytes): [0, 128) for the struct read back, [128, 176) for a request, [176, 180) for an
// out pointer.
const SCRATCH_BYTES = 192;
const SCRATCH_REQUEST = 128;
const SCRATCH_POINTER = 176;

export class MrmeshDecoder {
  // options: { memoryLimit, maxFaces } as in mrm_decoder_options (0 or absent: the defaults).
  constructor(module, { memoryLimit = 0, maxFaces = 0 } = {}) {
    this.m = module;
    this.decoder = 0;
    this.input = 0; // heap buffer for feed(), grown as needed
    this.inputCapacity = 0;
    this.streamError = null; // the sticky error of a damaged stream, once feed() or finish() threw
    this.scratch = module._malloc(SCRATCH_BYTES);
    if (!this.scratch) throw new MrmeshError(-7, 'MRM_ERROR_OUT_OF_MEMORY', 'no memory for the decoder');
    const m = this.m;
    const s = this.scratch;
    writeU64(m, s, memoryLimit);
    writeU64(m, s + 8, maxFaces);
    m.HEAPU32[(s + 16) >>> 2] = 0; // allocator: the C++ runtime's
    const result = m._mrm_decoder_create(s, s + SCRATCH_POINTER);
    if (result !== RESULT_OK) {
      m._free(this.scratch);
      this.scratch = 0;
      throw new MrmeshError(result, this.resultName(result), 'mrm_decoder_create failed');
    }
    this.decoder = m.HEAPU32[(s + SCRATCH_POINTER) >>> 2];
  }

  static async create({ moduleUrl, factory, wasmBinary, locateFile, ...options } = {}) {
    return new MrmeshDecoder(await loadMrmeshModule({ moduleUrl, factory, wasmBinary, locateFile }), options);
  }

  // Frees the decoder and the wrapper's heap buffers; calling it again does nothing.
  destroy() {
    if (this.decoder) this.m._mrm_decoder_destroy(this.decoder);
    if (this.input) this.m._free(this.input);
    if (this.scratch) this.m._free(this.scratch);
    this.decoder = this.input = this.scratch = 0;
    this.inputCapacity = 0;
  }

  resultName(result) {
    return this.m.UTF8ToString(this.m._mrm_result_name(result));
  }

  message() {
    return this.decoder ? this.m.UTF8ToString(this.m._mrm_decoder_message(this.decoder)) : '';
  }

  fail(result) {
    throw new MrmeshError(result, this.resultName(result), this.message());
  }

  live() {
    if (!this.decoder) throw new MrmeshError(-9, 'MRM_ERROR_BAD_ARGUMENT', 'the decoder was destroyed');
    // The C API answers MRM_NEED_MORE_DATA to queries on a damaged stream; say why instead.
    if (this.streamError) throw this.streamError;
  }

  failStream(result) {
    try {
      this.fail(result);
    } catch (error) {
      this.streamError = error;
      throw error;
    }
  }

  // Appends bytes of the stream (a Uint8Array, ArrayBuffer or typed-array view). Returns true
  // once the checkpoint table is known, false before; throws on a damaged stream (sticky).
  feed(bytes) {
    this.live();
    const data =
      bytes instanceof Uint8Array
        ? bytes
        : ArrayBuffer.isView(bytes)
        ? new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength)
        : new Uint8Array(bytes);
    const m = this.m;
    if (data.length > this.inputCapacity) {
      const capacity = Math.max(data.length, 2 * this.inputCapacity, 65536);
      const pointer = m._malloc(capacity);
      if (!pointer) throw new MrmeshError(-7, 'MRM_ERROR_OUT_OF_MEMORY', `no memory for ${data.length} input bytes`);
      if (this.input) m._free(this.input);
      this.input = pointer;
      this.inputCapacity = capacity;
    }
    m.HEAPU8.set(data, this.input);
    const result = m._mrm_decoder_feed(this.decoder, this.input, data.length);
    if (result === RESULT_OK) return true;
    if (result === RESULT_NEED_MORE_DATA) return false;
    this.failStream(result);
  }

  // Says the stream ended. Returns true, or false when it ended before the checkpoint table
  // was complete; throws on other errors.
  finish() {
    this.live();
    const result = this.m._mrm_decoder_finish(this.decoder);
    if (result === RESULT_OK) return true;
    if (result === RESULT_NEED_MORE_DATA) return false;
    this.failStream(result);
  }

  // What the file holds (mrm_file_info, camel-cased), or null before the checkpoint table is in.
  fileInfo() {
    this.live();
    const m = this.m;
    const s = this.scratch;
    const result = m._mrm_decoder_file_info(this.decoder, s);
    if (result === RESULT_NEED_MORE_DATA) return null;
    if (result !== RESULT_OK) this.fail(result);
    const u32 = (offset) => m.HEAPU32[(s + offset) >>> 2];
    const f64 = (offset) => m.HEAPF64[(s + offset) >>> 3];
    return {
      formatVersion: u32(0),
      levels: u32(4),
      wavelet: u32(8) === 0 ? 'lazy' : 'lifted',
      baseVertices: u32(12),
      baseFaces: u32(16),
      checkpoints: u32(20),
      reachedCheckpoint: u32(24),
      complete: u32(28) !== 0,
      coefficients: readU64(m, s + 32),
      bytesReceived: readU64(m, s + 40),
      boxMin: [f64(48), f64(56), f64(64)],
      boxMax: [f64(72), f64(80), f64(88)],
      eps1: f64(96),
      eps2: f64(104),
    };
  }

  // Checkpoint `index` of the table (mrm_checkpoint_info, camel-cased).
  checkpoint(index) {
    this.live();
    const m = this.m;
    const s = this.scratch;
    const result = m._mrm_decoder_checkpoint_info(this.decoder, index >>> 0, s);
    if (result !== RESULT_OK) this.fail(result);
    return {
      index,
      endOffset: readU64(m, s),
      coefficients: readU64(m, s + 8),
      faces: readU64(m, s + 16),
      vertices: readU64(m, s + 24),
      level: m.HEAP32[(s + 32) >>> 2],
      reached: m.HEAPU32[(s + 36) >>> 2] !== 0,
      errorBound: m.HEAPF64[(s + 40) >>> 3],
    };
  }

  // Decodes a level of detail. request: { mode: 'complete' | 'checkpoint' | 'tolerance' |
  // 'faces' | 'bytes' | 'level', checkpoint, tolerance, faces, bytes, level, uniform }.
  // Returns { positions: Float32Array, normals: Float32Array, indices: Uint32Array,
  // errorBound, checkpoint, level, vertexCount, triangleCount }, copies the caller owns.
  decode(request = {}) {
    this.live();
    const info = this.decodeInto(request);
    return { ...info, ...this.writeMesh(info) };
  }

  // Prepares a geomorph between two reached checkpoints (mrm_decoder_decode_morph): returns
  // the fine checkpoint's mesh like decode(); morphPositions(t) then gives the blend.
  decodeMorph(coarseCheckpoint, fineCheckpoint) {
    this.live();
    const m = this.m;
    const s = this.scratch;
    const result = m._mrm_decoder_decode_morph(this.decoder, coarseCheckpoint >>> 0, fineCheckpoint >>> 0, s);
    if (result !== RESULT_OK) this.fail(result);
    const info = this.readMeshInfo();
    this.morphVertexCount = info.vertexCount;
    return { ...info, ...this.writeMesh(info) };
  }

  // Positions (1 − t)·coarse + t·fine after decodeMorph(), as a new Float32Array.
  morphPositions(t) {
    this.live();
    const count = 3 * (this.morphVertexCount || 0);
    return this.withBuffer(count * 4, (pointer) => {
      const result = this.m._mrm_decoder_write_morph_positions(this.decoder, t, pointer, count);
      if (result !== RESULT_OK) this.fail(result);
      return this.m.HEAPF32.slice(pointer >>> 2, (pointer >>> 2) + count);
    });
  }

  decodeInto(request) {
    const mode = LOD_MODES[request.mode ?? 'complete'];
    if (mode === undefined) throw new MrmeshError(-9, 'MRM_ERROR_BAD_ARGUMENT', `unknown mode ${request.mode}`);
    const m = this.m;
    const r = this.scratch + SCRATCH_REQUEST;
    m.HEAP32[r >>> 2] = mode;
    m.HEAPU32[(r + 4) >>> 2] = (request.checkpoint ?? 0) >>> 0;
    m.HEAPF64[(r + 8) >>> 3] = Number(request.tolerance ?? 0);
    writeU64(m, r + 16, request.faces ?? 0);
    writeU64(m, r + 24, request.bytes ?? 0);
    m.HEAPU32[(r + 32) >>> 2] = (request.level ?? 0) >>> 0;
    m.HEAPU32[(r + 36) >>> 2] = request.uniform ? 1 : 0;
    const result = m._mrm_decoder_decode(this.decoder, r, this.scratch);
    if (result !== RESULT_OK) this.fail(result);
    return this.readMeshInfo();
  }

  readMeshInfo() {
    const m = this.m;
    const s = this.scratch;
    return {
      vertexCount: readU64(m, s),
      triangleCount: readU64(m, s + 8),
      checkpoint: m.HEAPU32[(s + 16) >>> 2],
      level: m.HEAPU32[(s + 20) >>> 2],
      errorBound: m.HEAPF64[(s + 24) >>> 3],
    };
  }

  // The decoded mesh's arrays, each written into one heap buffer and copied out.
  writeMesh(info) {
    const m = this.m;
    const vertexFloats = 3 * info.vertexCount;
    const indexCount = 3 * info.triangleCount;
    const write = (count, call, heap) =>
      this.withBuffer(count * 4, (pointer) => {
        const result = call(this.decoder, pointer, count);
        if (result !== RESULT_OK) this.fail(result);
        return m[heap].slice(pointer >>> 2, (pointer >>> 2) + count);
      });
    return {
      positions: write(vertexFloats, m._mrm_decoder_write_positions, 'HEAPF32'),
      normals: write(vertexFloats, m._mrm_decoder_write_normals, 'HEAPF32'),
      indices: write(indexCount, m._mrm_decoder_write_indices, 'HEAPU32'),
    };
  }

  withBuffer(bytes, use) {
    const pointer = this.m._malloc(Math.max(bytes, 4));
    if (!pointer) throw new MrmeshError(-7, 'MRM_ERROR_OUT_OF_MEMORY', `no memory for ${bytes} output bytes`);
    try {
      return use(pointer);
    } finally {
      this.m._free(pointer);
    }
  }
}
