// Shared by the web/ tests: paths, a sample .mrm made by the CLI, and a static http server on
// 127.0.0.1 for the example page.
import { execFileSync } from 'node:child_process';
import { createReadStream, existsSync, mkdtempSync, readFileSync, rmSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { dirname, extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

export const webDir = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const repoDir = resolve(webDir, '..');
// The CLI and the wasm build, from the environment (tests/test_wasm.cpp sets both) or the
// repository's default build folders.
export const cliPath = process.env.MRMESH_CLI ?? join(repoDir, 'build', 'mrmesh');
export const wasmDir = process.env.MRMESH_WASM_DIR ?? join(repoDir, 'build-wasm');

export function requireInputs() {
  for (const path of [cliPath, join(wasmDir, 'mrmesh_decoder.js'), join(wasmDir, 'mrmesh_decoder.wasm')])
    if (!existsSync(path)) throw new Error(`missing ${path} (build the CLI and run scripts/build-wasm.sh)`);
}

export function runCli(args) {
  return execFileSync(cliPath, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

// data/spot.obj encoded as the example does; { dir, path, bytes, info } where info is
// `mrmesh info --json`. remove() deletes the folder.
export function makeSample() {
  const dir = mkdtempSync(join(tmpdir(), 'mrmesh-web-'));
  const path = join(dir, 'spot.mrm');
  runCli(['encode', join(repoDir, 'data', 'spot.obj'), path, '--eps1', '0.5%', '--eps2', '0.5%']);
  const info = JSON.parse(runCli(['info', '--json', path]));
  return { dir, path, bytes: readFileSync(path), info, remove: () => rmSync(dir, { recursive: true, force: true }) };
}

// The counts of an OBJ file the CLI wrote.
export function objCounts(path) {
  let vertices = 0;
  let triangles = 0;
  for (const line of readFileSync(path, 'utf8').split('\n')) {
    if (line.startsWith('v ')) ++vertices;
    else if (line.startsWith('f ')) ++triangles;
  }
  return { vertices, triangles };
}

const types = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.mrm': 'application/octet-stream',
};

// Serves each URL prefix of `routes` ({ '/web/': folder, ... }) from its folder, GET only,
// never outside the folder. trickle: { bytes, ms } sends bodies in pieces of `bytes` with a
// pause of `ms` between them, so the page's reader sees the file arrive in parts.
export async function serve(routes, { trickle } = {}) {
  const server = createServer((request, response) => {
    const url = new URL(request.url, 'http://127.0.0.1');
    const prefix = Object.keys(routes).find((p) => url.pathname.startsWith(p));
    const root = prefix && resolve(routes[prefix]);
    const file = root && normalize(join(root, decodeURIComponent(url.pathname.slice(prefix.length))));
    if (request.method !== 'GET' || !file || !(file === root || file.startsWith(root + sep)) || !existsSync(file) ||
        !statSync(file).isFile()) {
      response.writeHead(404).end();
      return;
    }
    const size = statSync(file).size;
    response.writeHead(200, {
      'Content-Type': types[extname(file)] ?? 'application/octet-stream',
      'Content-Length': size,
      'Cache-Control': 'no-store',
    });
    if (!trickle || extname(file) !== '.mrm') {
      createReadStream(file).pipe(response);
      return;
    }
    const data = readFileSync(file);
    let offset = 0;
    const next = () => {
      if (offset >= data.length) return response.end();
      response.write(data.subarray(offset, offset + trickle.bytes));
      offset += trickle.bytes;
      setTimeout(next, trickle.ms);
    };
    next();
  });
  await new Promise((resolveListen) => server.listen(0, '127.0.0.1', resolveListen));
  return { url: `http://127.0.0.1:${server.address().port}`, close: () => new Promise((r) => server.close(r)) };
}
