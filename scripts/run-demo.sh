#!/usr/bin/env bash
# Installs what is missing, builds build/mrmesh, and runs it on the sample mesh in data/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)" --target mrmesh
mkdir -p out
./build/mrmesh check data/spot.obj
./build/mrmesh convert data/spot.obj out/spot.ply
./build/mrmesh compare data/spot.obj out/spot.ply --samples 200000
