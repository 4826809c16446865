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
  clang libclang-rt-14-dev
  chromium
  emscripten
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present" >&2
fi

# npm packages pinned by a package-lock.json, installed with `npm ci` only when node_modules
# was not installed from this very lock (npm ci writes node_modules/.package-lock.json; a copy
# of the lock beside it is the stamp). Without node or npm the tests that need them skip.
npm_ci() { # folder, what its tests are, extra npm flags...
  local dir="$root/$1" what=$2
  shift 2
  if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    echo "setup: node or npm not found; $what will be skipped" >&2
    return
  fi
  local stamp="$dir/node_modules/.mrmesh-lock-installed"
  if [ -f "$stamp" ] && cmp -s "$stamp" "$dir/package-lock.json"; then
    echo "setup: $(basename "$dir") node_modules up to date" >&2
  else
    echo "setup: npm ci in $(basename "$dir")" >&2
    (cd "$dir" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci "$@" --no-audit --no-fund --loglevel=error >/dev/null)
    cp "$dir/package-lock.json" "$stamp"
  fi
}
root="$(cd "$(dirname "$0")/.." && pwd)"
# tests/js: gltf-validator, three and playwright-core for tests/test_js_clients.cpp.
npm_ci tests/js "the JS client tests (tests/js)"
# web/: three, playwright-core and zstd-napi for the WebAssembly decoder's wrapper, example and
# tests (tests/test_wasm.cpp). zstd-napi is there for the zstd C sources it ships, which
# scripts/build-wasm.sh compiles; --ignore-scripts keeps npm from building or fetching its
# native addon.
npm_ci web "the WebAssembly tests (web/)" --ignore-scripts
