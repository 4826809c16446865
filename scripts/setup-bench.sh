#!/usr/bin/env bash
# Installs what bench/peers/run.py needs beyond scripts/setup.sh: Debian's python3-matplotlib
# (for /usr/bin/python3, which the script runs under), the draco CLI tools and node, then the
# pinned npm packages of bench/peers (gltfpack, meshoptimizer) from its package-lock.json.
# Idempotent: `apt-get update` only when a package is missing, `npm ci` only when
# bench/peers/node_modules was not installed from this very lock.
set -euo pipefail

packages=(python3-matplotlib draco)
# node and npm may come from elsewhere than Debian (npm does on the project's machine): Debian's
# only when either is missing.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup-bench: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup-bench: all packages present" >&2
fi

dir="$(cd "$(dirname "$0")/.." && pwd)/bench/peers"
stamp="$dir/node_modules/.mrmesh-lock-installed"
if [ -f "$stamp" ] && cmp -s "$stamp" "$dir/package-lock.json"; then
  echo "setup-bench: bench/peers node_modules up to date" >&2
else
  echo "setup-bench: npm ci in bench/peers" >&2
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  cp "$dir/package-lock.json" "$stamp"
fi
