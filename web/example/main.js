// Streams an .mrm file over http and shows each checkpoint as soon as its bytes are in.
//
// Query parameters:
//   src=URL      the .mrm file (default ../../build-wasm/spot.mrm)
//   chunk=N      feed the decoder at most N bytes at a time (default: as the network delivers)
//   delay=MS     wait MS milliseconds between fed pieces, so the refinement can be watched
//   wasm=URL     mrmesh_decoder.js (default ../../build-wasm/mrmesh_decoder.js)
//
// For tests: window.mrmeshProgress lists every displayed checkpoint as
// { checkpoint, triangles, errorBound, bytes } (bytes fed when it was displayed);
// window.mrmeshDone is true once the stream ended, window.mrmeshError holds a failure.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { loadMrmeshModule, MrmeshDecoder } from '../mrmesh.js';

const params = new URLSearchParams(location.search);
const src = params.get('src') ?? '../../build-wasm/spot.mrm';
const chunk = Math.max(0, parseInt(params.get('chunk') ?? '0', 10) || 0);
const delay = Math.max(0, parseInt(params.get('delay') ?? '0', 10) || 0);
const wasmUrl = new URL(params.get('wasm') ?? '../../build-wasm/mrmesh_decoder.js', location.href);

window.mrmeshProgress = [];
window.mrmeshDone = false;
window.mrmeshError = null;

const overlay = document.getElementById('overlay');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
renderer.setClearColor(0x20242b);
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.01, 1000);
camera.position.set(0, 0, 3);
const controls = new OrbitControls(camera, renderer.domElement);
const material = new THREE.MeshStandardMaterial({ color: 0xd8c8a8, roughness: 0.7, metalness: 0.0 });
const mesh = new THREE.Mesh(new THREE.BufferGeometry(), material);
scene.add(mesh);

function render() {
  controls.update();
  sun.position.copy(camera.position).add(new THREE.Vector3(1, 2, 0));
  renderer.render(scene, camera);
}
renderer.setAnimationLoop(render);
window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
});

// Looks at the original mesh's bounding box from the front (+z), a little above.
function frame(info) {
  const min = new THREE.Vector3(...info.boxMin);
  const max = new THREE.Vector3(...info.boxMax);
  const center = min.clone().add(max).multiplyScalar(0.5);
  const radius = Math.max(max.distanceTo(min) / 2, 1e-9);
  const distance = radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.position.copy(center).add(new THREE.Vector3(0.35, 0.3, 1).normalize().multiplyScalar(distance));
  camera.updateProjectionMatrix();
  controls.target.copy(center);
}

function show(decoded) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(decoded.positions, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(decoded.normals, 3));
  geometry.setIndex(new THREE.BufferAttribute(decoded.indices, 1));
  mesh.geometry.dispose();
  mesh.geometry = geometry;
  render();
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

function describe(info, decoded, bytes, total) {
  const diagonal = Math.hypot(...info.boxMax.map((v, i) => v - info.boxMin[i]));
  const percent = diagonal > 0 ? ` = ${((100 * decoded.errorBound) / diagonal).toPrecision(3)}% of diagonal` : '';
  return (
    `checkpoint ${decoded.checkpoint} of ${info.checkpoints - 1}\n` +
    `${decoded.triangleCount.toLocaleString('en')} triangles, ${decoded.vertexCount.toLocaleString('en')} vertices\n` +
    `error bound ${decoded.errorBound.toPrecision(3)}${percent}\n` +
    `${bytes.toLocaleString('en')}${total ? ` of ${total.toLocaleString('en')}` : ''} bytes`
  );
}

async function main() {
  const module = await loadMrmeshModule({ moduleUrl: wasmUrl });
  const decoder = new MrmeshDecoder(module);
  try {
    const response = await fetch(src, { cache: 'no-store' });
    if (!response.ok) throw new Error(`${src}: HTTP ${response.status}`);
    const total = Number(response.headers.get('Content-Length')) || 0;
    const reader = response.body.getReader();
    let bytes = 0;
    let shown = -1;
    let framed = false;
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      const step = chunk || value.length;
      for (let offset = 0; offset < value.length; offset += step) {
        const piece = value.subarray(offset, Math.min(offset + step, value.length));
        const ready = decoder.feed(piece);
        bytes += piece.length;
        if (ready) {
          const info = decoder.fileInfo();
          if (!framed) {
            frame(info);
            framed = true;
          }
          if (info.reachedCheckpoint > shown) {
            const decoded = decoder.decode({ mode: 'checkpoint', checkpoint: info.reachedCheckpoint });
            show(decoded);
            shown = decoded.checkpoint;
            window.mrmeshProgress.push({
              checkpoint: decoded.checkpoint,
              triangles: decoded.triangleCount,
              errorBound: decoded.errorBound,
              bytes,
            });
            overlay.textContent = describe(info, decoded, bytes, total);
          }
        }
        if (delay) await sleep(delay);
      }
    }
    if (!decoder.finish()) throw new Error(`${src}: the stream ended before the checkpoint table`);
    const info = decoder.fileInfo();
    if (!info.complete) overlay.textContent += '\n(stream cut: the file is incomplete)';
  } finally {
    decoder.destroy();
  }
  render();
  window.mrmeshDone = true;
}

main().catch((error) => {
  window.mrmeshError = String(error?.message ?? error);
  overlay.textContent = `error: ${window.mrmeshError}`;
  console.error(error);
});
