#!/usr/bin/env bash
# Installs every Debian 12 package that mrmesh's build and tests need.
# Idempotent: runs `apt-get update` only when a package is missing.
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
