#!/usr/bin/env bash
# Builds the decoder as WebAssembly with Debian's emscripten: build-wasm/mrmesh_decoder.js and
# build-wasm/mrmesh_decoder.wasm (an ES module factory, see web/mrmesh.js). Needs the
# emscripten package and web/node_modules (scripts/setup.sh), which holds zstd's C sources.
# Options are passed to the CMake configure step, e.g. -DMRMESH_WASM_SINGLE_FILE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v emcmake >/dev/null 2>&1; then
  echo "build-wasm: emscripten not found (scripts/setup.sh installs it)" >&2
  exit 1
fi
# Debian's emscripten runs its JS tools from Debian's node modules.
export NODE_PATH="${NODE_PATH:-/usr/share/nodejs}"
emcmake cmake -S web/wasm -B build-wasm -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build-wasm -j "$(nproc)"
ls -l build-wasm/mrmesh_decoder.js build-wasm/mrmesh_decoder.wasm 2>/dev/null | awk '{print "build-wasm: " $NF ": " $5 " bytes"}' >&2
