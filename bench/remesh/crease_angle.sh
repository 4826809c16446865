#!/bin/bash
# The table of docs/crease-alignment.md: `remesh` with --crease-angle off and 40 on the shared
# meshes and the hard cases of make_hard.py, at the sweep's tolerances (scans 0.25%).
# Usage: bench/remesh/crease_angle.sh [MRMESH] [HARD_DIR] [SHARED_DIR]
# Run by hand; prints one line per mesh and setting.
set -u
M=${1:-build/mrmesh}
HARD=${2:-/tmp/hard} # python3 bench/remesh/make_hard.py /tmp/hard
S=${3:-../shared/meshes}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for spec in "$S/drc_car.drc 0.5%" "$S/featuretype.stl 0.5%" "$HARD/cube_fine.obj 0.5%" "$S/gltf_Fox.glb 0.5%" \
    "$S/gltf_Suzanne/Suzanne.gltf 0.5%" "$HARD/cad_plate_holes.obj 0.5%" "$HARD/l_sheet.obj 0.5%" \
    "$S/cow.obj 0.25%" "$S/bunny.ply 0.25%" "$S/homer.obj 0.25%" "$S/joined_tetrahedra.obj 0.5%"; do
    set -- $spec
    f=$1 e=$2
    [ -e "$f" ] || { echo "$(basename "$f"): absent"; continue; }
    for a in off 40; do
        s0=$(date +%s.%N)
        timeout 300 "$M" remesh "$f" "$TMP/m.obj" --eps1 "$e" --crease-angle $a --stats "$TMP/m.json" >/dev/null 2>"$TMP/m.err"
        rc=$?
        t=$(python3 -c "import time; print(round(time.time() - $s0, 1))")
        if [ $rc != 0 ]; then echo "$(basename "$f") $e $a FAIL $(tail -1 "$TMP/m.err" | cut -c1-150) ${t}s"; continue; fi
        python3 - "$TMP/m.json" "$(basename "$f")" "$e" "$a" "$t" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); c = d.get('creases', {})
print(sys.argv[2], sys.argv[3], sys.argv[4], 'base', d['base_faces'], 'J', d['level'], 'remesh', d['remesh_faces'],
      'err%', round(d['eps1_achieved'] / d['diagonal'] * 100, 3), 'aligned', c.get('aligned'), 'sheets', c.get('sheets'),
      'polygon', c.get('polygon_sheets'), 'own', c.get('trivial_sheets'), sys.argv[5] + 's', c.get('fallback_reason', '')[:90])
PY
    done
done
