#!/usr/bin/env bash
# Installs what is missing, builds build/mrmesh, and runs it on the sample mesh in data/:
# check it, remesh it within 0.5% of its diagonal (with the stages as coloured PLY files),
# and measure the remesh against the input independently.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)" --target mrmesh
mkdir -p out
./build/mrmesh check data/spot.obj
./build/mrmesh remesh data/spot.obj out/spot_remesh.ply --eps1 0.5% --stats out/spot_remesh.json --debug-dir out/spot_stages
./build/mrmesh compare data/spot.obj out/spot_remesh.ply --samples 200000
echo "wrote out/spot_remesh.ply, out/spot_remesh.json and the stages in out/spot_stages/"
