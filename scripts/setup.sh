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
  libtinygltf-dev nlohmann-json3-dev libstb-dev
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

# The glTF clients' tests (tests/test_js_clients.cpp) skip without node or these packages.
js_dir="$(cd "$(dirname "$0")/.." && pwd)/tests/js"
if command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1; then
  # npm ci writes node_modules/.package-lock.json; a copy of the lock beside it says that
  # node_modules was installed from this very lock.
  stamp="$js_dir/node_modules/.mrmesh-lock-installed"
  if [ -f "$stamp" ] && cmp -s "$stamp" "$js_dir/package-lock.json"; then
    echo "setup: tests/js node_modules up to date" >&2
  else
    echo "setup: npm ci in tests/js" >&2
    (cd "$js_dir" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error >/dev/null)
    cp "$js_dir/package-lock.json" "$stamp"
  fi
else
  echo "setup: node or npm not found; the JS client tests (tests/js) will be skipped" >&2
fi

# web/ (the WebAssembly decoder's wrapper, example and tests): three, playwright-core and
# zstd-napi, pinned by web/package-lock.json. zstd-napi is there for the zstd C sources it
# ships, which scripts/build-wasm.sh compiles; --ignore-scripts keeps npm from building or
# fetching its native addon. Its tests (tests/test_wasm.cpp) skip without node or these.
web_dir="$(cd "$(dirname "$0")/.." && pwd)/web"
if command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1; then
  web_stamp="$web_dir/node_modules/.mrmesh-lock-installed"
  if [ -f "$web_stamp" ] && cmp -s "$web_stamp" "$web_dir/package-lock.json"; then
    echo "setup: web node_modules up to date" >&2
  else
    echo "setup: npm ci in web" >&2
    (cd "$web_dir" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --ignore-scripts --no-audit --no-fund --loglevel=error >/dev/null)
    cp "$web_dir/package-lock.json" "$web_stamp"
  fi
else
  echo "setup: node or npm not found; the WebAssembly tests (web/) will be skipped" >&2
fi
