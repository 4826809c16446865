#!/usr/bin/env bash
# Installs what is missing, builds build/mrmesh, and runs the main job on the sample mesh in
# data/: encode it as .mrm (remesh within 0.5% of its diagonal, wavelet compression within a
# further 0.5%), describe the file, decode three levels of detail from it, measure the finest
# against the input independently, and draw the contact sheet of the pipeline (Colour Plate 1 of
# Eck et al.). Everything goes to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)" --target mrmesh
mkdir -p out
./build/mrmesh check data/spot.obj
./build/mrmesh encode data/spot.obj out/spot.mrm --eps1 0.5% --eps2 0.5% --stats out/spot_encode.json
./build/mrmesh info out/spot.mrm
./build/mrmesh decode out/spot.mrm out/spot_base.ply --level 0
./build/mrmesh decode out/spot.mrm out/spot_2pct.ply --tolerance 2%
./build/mrmesh decode out/spot.mrm out/spot_full.ply
./build/mrmesh compare data/spot.obj out/spot_full.ply --samples 200000
./build/mrmesh sheet data/spot.obj out/spot_sheet.png --eps1 0.5% --eps2 0.5% --view=-140,20
echo "wrote out/spot.mrm, its statistics out/spot_encode.json and three levels of detail out/spot_{base,2pct,full}.ply and the contact sheet out/spot_sheet.png"
