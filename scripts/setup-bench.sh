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

root="$(cd "$(dirname "$0")/.." && pwd)"
tag=setup-bench
. "$root/scripts/install-lib.sh"
install_debian_packages "${packages[@]}"
# bench/peers: gltfpack and meshoptimizer for bench/peers/run.py.
npm_ci bench/peers "bench/peers/run.py"
