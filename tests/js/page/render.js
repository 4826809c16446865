// Loads a glTF/GLB with three.js's GLTFLoader (DRACOLoader for KHR_draco_mesh_compression) and
// renders one level at a time into the page's canvas; render.mjs takes the screenshots.
// window.mrmesh = { setup, load, show, countPixels } is driven by render.mjs through playwright.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';

let renderer, camera, background;
const levels = []; // Object3D per level of the loaded file: [scene, coarser nodes...]

function setup({ width, height, box, background: bg }) {
  const canvas = document.getElementById('view');
  // No antialiasing: every pixel is covered or not at its centre, like the test's rasteriser.
  renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height);
  background = new THREE.Color().setRGB(bg[0] / 255, bg[1] / 255, bg[2] / 255, THREE.SRGBColorSpace);
  renderer.setClearColor(background, 1);
  const [left, right, bottom, top, near, far] = box;
  camera = new THREE.OrthographicCamera(left, right, top, bottom, near, far); // at the origin, looking down -z
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return { webgl: gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER), three: THREE.REVISION,
           subpixelBits: gl.getParameter(gl.SUBPIXEL_BITS) };
}

function triangleCount(object) {
  let n = 0;
  object.traverse((o) => {
    if (!o.isMesh) return;
    const g = o.geometry;
    n += (g.index ? g.index.count : g.attributes.position.count) / 3;
  });
  return n;
}

// Loads url; returns the levels: the default scene (node 0, the finest) and then every node that
// node 0's MSFT_lod lists, loaded by the parser as a client that switches levels would.
async function load(url) {
  const draco = new DRACOLoader();
  draco.setDecoderPath('/three/examples/jsm/libs/draco/'); // served locally from node_modules
  const loader = new GLTFLoader();
  loader.setDRACOLoader(draco);
  const gltf = await loader.loadAsync(url);
  levels.length = 0;
  const json = gltf.parser.json;
  const out = [];
  levels.push(gltf.scene);
  out.push({ node: 0, name: json.nodes[0].name ?? '', triangles: triangleCount(gltf.scene),
             sceneNodes: gltf.scene.children.length });
  const ids = json.nodes[0].extensions?.MSFT_lod?.ids ?? [];
  for (const id of ids) {
    const node = await gltf.parser.getDependency('node', id);
    levels.push(node);
    out.push({ node: id, name: json.nodes[id].name ?? '', triangles: triangleCount(node), sceneNodes: 1 });
  }
  draco.dispose(); // only now: the coarser levels above are decoded on demand
  return out;
}

// Renders level i alone, lit by white lights only: the model (white default material) is grey,
// never the saturated background colour.
function show(i) {
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 1.5));
  const sun = new THREE.DirectionalLight(0xffffff, 2.5);
  sun.position.set(0.5, 1, 2);
  scene.add(sun);
  scene.add(levels[i]);
  renderer.render(scene, camera);
  scene.remove(levels[i]);
}

// Decodes a PNG screenshot (base64) with the browser's image decoder and counts the pixels
// whose colour differs from the background by more than tol in some channel.
async function countPixels(pngBase64, bg, tol) {
  const bytes = Uint8Array.from(atob(pngBase64), (c) => c.charCodeAt(0));
  const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }),
                                         { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  const c = new OffscreenCanvas(bitmap.width, bitmap.height);
  const ctx = c.getContext('2d', { willReadFrequently: true });
  ctx.drawImage(bitmap, 0, 0);
  const d = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
  let count = 0, minX = bitmap.width, minY = bitmap.height, maxX = -1, maxY = -1;
  let lumaMin = 255, lumaMax = 0;
  for (let y = 0, k = 0; y < bitmap.height; ++y) {
    for (let x = 0; x < bitmap.width; ++x, k += 4) {
      const r = d[k], g = d[k + 1], b = d[k + 2];
      if (Math.abs(r - bg[0]) <= tol && Math.abs(g - bg[1]) <= tol && Math.abs(b - bg[2]) <= tol) continue;
      ++count;
      if (x < minX) minX = x;
      if (x > maxX) maxX = x;
      if (y < minY) minY = y;
      if (y > maxY) maxY = y;
      lumaMin = Math.min(lumaMin, r, g, b);
      lumaMax = Math.max(lumaMax, r, g, b);
    }
  }
  return { width: bitmap.width, height: bitmap.height, pixels: count,
           bbox: count ? [minX, minY, maxX, maxY] : [], channelRange: count ? [lumaMin, lumaMax] : [] };
}

window.mrmesh = { setup, load, show, countPixels };
window.mrmeshReady = true;
