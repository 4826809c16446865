#!/usr/bin/env bash
# Installs every Debian 12 package that mrmesh's build and tests need, then the npm packages
# of tests/js (the JS clients) and web/ (the WebAssembly decoder), each pinned by its
# package-lock.json, when node and npm are there. Idempotent: runs `apt-get update` only when
# a package is missing, `npm ci` only when a node_modules does not match its lock.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libzstd-dev zstd
  libeigen3-dev
  libcgal-dev libgmp-dev libmpfr-dev
  libdraco-dev draco
  libtinygltf-dev nlohmann-json3-dev libstb-dev fonts-dejavu-core
  libcli11-dev
  doctest-dev
  python3-dev python3-numpy python3-pybind11 python3-pytest
  clang libclang-rt-14-dev
  chromium
  emscripten
)

root="$(cd "$(dirname "$0")/.." && pwd)"
tag=setup
. "$root/scripts/install-lib.sh"
install_debian_packages "${packages[@]}"

# tests/js: gltf-validator, three and playwright-core for tests/test_js_clients.cpp.
npm_ci tests/js "the JS client tests (tests/js)"
# web/: three, playwright-core and zstd-napi for the WebAssembly decoder's wrapper, example and
# tests (tests/test_wasm.cpp). zstd-napi is there for the zstd C sources it ships, which
# scripts/build-wasm.sh compiles; --ignore-scripts keeps npm from building or fetching its
# native addon.
npm_ci web "the WebAssembly tests (web/)" --ignore-scripts
