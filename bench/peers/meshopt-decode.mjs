// Decodes a .glb written by gltfpack (plain, or EXT/KHR_meshopt_compression, with or without
// KHR_mesh_quantization) to a binary little-endian PLY of float positions and triangles, with
// every node's world transform and every accessor's normalization applied, so that what
// `mrmesh compare` measures is the geometry a glTF viewer would draw, in the original's
// coordinates (gltfpack's quantization moves the dequantization into the node transform).
//
// Usage: node meshopt-decode.mjs IN.glb OUT.ply [repetitions]
// Prints one JSON object: {"triangles", "vertices", "decode_ms"}, excluding node start-up,
// file reading and the PLY writing from decode_ms.
// decode_ms is the best in-process time of the meshopt decode of every buffer view: what a
// loader runs before upload (KHR_mesh_quantization data goes to the GPU as it is, the
// dequantization being the node transform), so the float conversion below is not timed.
import { readFileSync, writeFileSync } from "node:fs";
import { MeshoptDecoder } from "meshoptimizer/decoder";

const [input, output, repsArg] = process.argv.slice(2);
if (!input || !output) {
  console.error("usage: node meshopt-decode.mjs IN.glb OUT.ply [repetitions]");
  process.exit(2);
}
const repetitions = Math.max(1, Number(repsArg ?? 5));

function parseGlb(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0, true) !== 0x46546c67) throw new Error(`${input}: not a .glb`);
  let json = null, bin = null;
  for (let at = 12; at < bytes.byteLength;) {
    const length = view.getUint32(at, true), type = view.getUint32(at + 4, true);
    const chunk = bytes.subarray(at + 8, at + 8 + length);
    if (type === 0x4e4f534a) json = JSON.parse(new TextDecoder().decode(chunk));
    else if (type === 0x004e4942) bin = chunk;
    at += 8 + length;
  }
  return { json, bin };
}

// Column-major 4x4 matrices, as glTF stores them.
function multiply(a, b) {
  const r = new Array(16).fill(0);
  for (let c = 0; c < 4; ++c)
    for (let row = 0; row < 4; ++row)
      for (let k = 0; k < 4; ++k) r[4 * c + row] += a[4 * k + row] * b[4 * c + k];
  return r;
}

function localMatrix(node) {
  if (node.matrix) return node.matrix;
  const [tx, ty, tz] = node.translation ?? [0, 0, 0];
  const [x, y, z, w] = node.rotation ?? [0, 0, 0, 1];
  const [sx, sy, sz] = node.scale ?? [1, 1, 1];
  return [
    (1 - 2 * (y * y + z * z)) * sx, 2 * (x * y + z * w) * sx, 2 * (x * z - y * w) * sx, 0,
    2 * (x * y - z * w) * sy, (1 - 2 * (x * x + z * z)) * sy, 2 * (y * z + x * w) * sy, 0,
    2 * (x * z + y * w) * sz, 2 * (y * z - x * w) * sz, (1 - 2 * (x * x + y * y)) * sz, 0,
    tx, ty, tz, 1,
  ];
}

const COMPONENTS = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };
const TYPES = {
  5120: [Int8Array, 127], 5121: [Uint8Array, 255], 5122: [Int16Array, 32767],
  5123: [Uint16Array, 65535], 5125: [Uint32Array, 0], 5126: [Float32Array, 0],
};

// The bytes of every buffer view, meshopt-decoded where the view is compressed.
function bufferViews(json, bin) {
  return json.bufferViews.map((v) => {
    const ext = v.extensions?.EXT_meshopt_compression ?? v.extensions?.KHR_meshopt_compression;
    if (!ext) return bin.subarray(v.byteOffset ?? 0, (v.byteOffset ?? 0) + v.byteLength);
    const source = bin.subarray(ext.byteOffset ?? 0, (ext.byteOffset ?? 0) + ext.byteLength);
    const target = new Uint8Array(ext.count * ext.byteStride);
    MeshoptDecoder.decodeGltfBuffer(target, ext.count, ext.byteStride, source, ext.mode, ext.filter);
    return target;
  });
}

// Reads an accessor as floats (normalized integers scaled to [-1, 1] or [0, 1]) or as integers.
function readAccessor(json, views, index) {
  const a = json.accessors[index];
  const [Type, normalizer] = TYPES[a.componentType];
  const n = COMPONENTS[a.type];
  const bytes = views[a.bufferView];
  const stride = json.bufferViews[a.bufferView].byteStride ?? n * Type.BYTES_PER_ELEMENT;
  const out = new Float64Array(a.count * n);
  const dv = new DataView(bytes.buffer, bytes.byteOffset + (a.byteOffset ?? 0));
  const get = {
    5120: (o) => dv.getInt8(o), 5121: (o) => dv.getUint8(o), 5122: (o) => dv.getInt16(o, true),
    5123: (o) => dv.getUint16(o, true), 5125: (o) => dv.getUint32(o, true), 5126: (o) => dv.getFloat32(o, true),
  }[a.componentType];
  for (let i = 0; i < a.count; ++i)
    for (let c = 0; c < n; ++c) {
      let x = get(i * stride + c * Type.BYTES_PER_ELEMENT);
      if (a.normalized) x = Math.max(x / normalizer, -1);
      out[i * n + c] = x;
    }
  return out;
}

// One merged mesh of every triangle primitive of the default scene, world transforms applied.
function decode(json, views) {
  const positions = [], indices = [];
  let base = 0;
  const visit = (nodeIndex, parent) => {
    const node = json.nodes[nodeIndex];
    const m = multiply(parent, localMatrix(node));
    if (node.mesh !== undefined)
      for (const prim of json.meshes[node.mesh].primitives) {
        if ((prim.mode ?? 4) !== 4) throw new Error(`${input}: primitive mode ${prim.mode} is not triangles`);
        const p = readAccessor(json, views, prim.attributes.POSITION);
        const count = p.length / 3;
        for (let i = 0; i < count; ++i) {
          const [x, y, z] = [p[3 * i], p[3 * i + 1], p[3 * i + 2]];
          positions.push(m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13],
                         m[2] * x + m[6] * y + m[10] * z + m[14]);
        }
        const idx = prim.indices !== undefined ? readAccessor(json, views, prim.indices)
                                               : Float64Array.from({ length: count }, (_, i) => i);
        for (const i of idx) indices.push(base + i);
        base += count;
      }
    for (const child of node.children ?? []) visit(child, m);
  };
  const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  for (const root of json.scenes[json.scene ?? 0].nodes) visit(root, identity);
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices) };
}

const { json, bin } = parseGlb(readFileSync(input));
await MeshoptDecoder.ready;
let best = Infinity, views = null;
for (let r = 0; r < repetitions; ++r) {
  const start = process.hrtime.bigint();
  views = bufferViews(json, bin);
  best = Math.min(best, Number(process.hrtime.bigint() - start) / 1e6);
}
const mesh = decode(json, views);

const vertices = mesh.positions.length / 3, triangles = mesh.indices.length / 3;
const header = `ply\nformat binary_little_endian 1.0\nelement vertex ${vertices}\nproperty float x\nproperty float y\n` +
  `property float z\nelement face ${triangles}\nproperty list uchar uint vertex_indices\nend_header\n`;
const body = Buffer.alloc(12 * vertices + 13 * triangles);
for (let i = 0; i < 3 * vertices; ++i) body.writeFloatLE(mesh.positions[i], 4 * i);
for (let t = 0; t < triangles; ++t) {
  const at = 12 * vertices + 13 * t;
  body.writeUInt8(3, at);
  for (let k = 0; k < 3; ++k) body.writeUInt32LE(mesh.indices[3 * t + k], at + 1 + 4 * k);
}
writeFileSync(output, Buffer.concat([Buffer.from(header), body]));
console.log(JSON.stringify({ triangles, vertices, decode_ms: best }));
