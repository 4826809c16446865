#!/usr/bin/env bash
# Regenerates the seed corpus fuzz/corpus/<target>/ from real files: the sample meshes of
# data/ (and a coarse level of detail of spot, decoded from its encoding) converted to every
# format the CLI writes, STL written here, .mrm encodings (format version 2) at a few
# tolerances with their checkpoint prefixes and a cut-off chunk, the base complex code of each
# of them, small licence-compatible files of the shared mesh
# folder when it is present (fuzz/README.md lists them and their licences), and a few
# hand-written files for syntax the writers never produce (ASCII and big-endian PLY, PLY
# triangle strips and a non-keyword header line, OFF comments and colours, OBJ relative
# indices and polygons, ASCII STL).
#
#   scripts/fuzz-corpus.sh [BUILD_DIR]   (default: build; needs BUILD_DIR/mrmesh and python3)
#
# Seeds are kept small (≤ 64 KB each) so that the committed corpus stays a few hundred KB and
# libFuzzer's mutations stay fast. The old corpus of every target is replaced; fuzz/crashes/
# is never touched.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
cli="$root/${1:-build}/mrmesh"
shared="${MRMESH_SHARED_MESHES:-$root/../shared/meshes}"
[ -x "$cli" ] || { echo "fuzz-corpus: build the CLI first ($cli)" >&2; exit 1; }
max_seed=65536

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
corpus="$root/fuzz/corpus"
targets=(mrm_header mrm_decode mrm_stream base_complex import_obj import_ply import_off
         import_stl import_gltf import_drc)
for t in "${targets[@]}"; do rm -rf "${corpus:?}/$t"; mkdir -p "$corpus/$t"; done

# seed TARGET NAME FILE: copies FILE as a seed unless it is too large.
seed() {
  local size
  size=$(stat -c %s "$3")
  if ((size > max_seed)); then
    echo "fuzz-corpus: skipping $2 ($size bytes > $max_seed)" >&2
    return
  fi
  install -m 0644 "$3" "$corpus/$1/$2"
}

mrm() { "$cli" -q "$@"; }

# ---- meshes: the samples and a coarse decoded level of spot ----
cp data/cat_head.obj "$work/cat_head.obj"
mrm encode data/spot.obj "$work/spot.mrm" --eps1 1% --eps2 1%
mrm decode "$work/spot.mrm" "$work/spot_coarse.obj" --faces 600
meshes=(cat_head spot_coarse)

for m in "${meshes[@]}"; do
  for ext in obj ply off glb gltf drc; do
    mrm convert "$work/$m.obj" "$work/$m.out.$ext"
  done
  seed import_obj "$m.obj" "$work/$m.out.obj"
  seed import_ply "$m.ply" "$work/$m.out.ply"
  seed import_off "$m.off" "$work/$m.out.off"
  seed import_gltf "$m.glb" "$work/$m.out.glb"
  seed import_gltf "$m.gltf" "$work/$m.out.gltf"
  seed import_drc "$m.drc" "$work/$m.out.drc"
  # STL, which the CLI does not write: binary and ASCII from the OBJ the CLI wrote.
  python3 - "$work/$m.out.obj" "$work/$m" <<'PY'
import struct, sys
src, stem = sys.argv[1], sys.argv[2]
v, f = [], []
for line in open(src):
    p = line.split()
    if p and p[0] == "v": v.append(tuple(map(float, p[1:4])))
    if p and p[0] == "f": f.append(tuple(int(x.split("/")[0]) - 1 for x in p[1:4]))
with open(stem + ".bin.stl", "wb") as out:
    out.write(b"mrmesh fuzz seed".ljust(80, b" ") + struct.pack("<I", len(f)))
    for t in f:
        out.write(struct.pack("<3f", 0, 0, 0))
        for i in t: out.write(struct.pack("<3f", *v[i]))
        out.write(b"\0\0")
with open(stem + ".ascii.stl", "w") as out:
    out.write("solid seed\n")
    for t in f[:150]:
        out.write("facet normal 0 0 0\n outer loop\n")
        for i in t: out.write("  vertex %.9g %.9g %.9g\n" % v[i])
        out.write(" endloop\nendfacet\n")
    out.write("endsolid seed\n")
PY
  seed import_stl "$m.bin.stl" "$work/$m.bin.stl"
  seed import_stl "$m.ascii.stl" "$work/$m.ascii.stl"
done
mrm decode "$work/spot.mrm" "$work/spot_coarse.draco.glb" --faces 600 --draco # KHR_draco_mesh_compression
seed import_gltf spot_coarse.draco.glb "$work/spot_coarse.draco.glb"
mrm decode "$work/spot.mrm" "$work/spot_coarse.draco.drc" --faces 600 --draco
seed import_drc spot_coarse.draco.drc "$work/spot_coarse.draco.drc"

# ---- .mrm: encodings at a few tolerances, their checkpoint prefixes and a cut chunk ----
mrm encode data/cat_head.obj "$work/cat_1.mrm" --eps1 1% --eps2 1%
mrm encode data/cat_head.obj "$work/cat_2.mrm" --eps1 2% --eps2 0.5%
mrm encode data/spot.obj "$work/spot_05.mrm" --eps1 0.5% --eps2 0.5%
cp "$work/spot.mrm" "$work/spot_1.mrm"
for f in cat_1 cat_2 spot_1 spot_05; do
  seed mrm_header "$f.mrm" "$work/$f.mrm"
  # Prefixes at checkpoints 0 and 2 and halfway into the chunk after checkpoint 1.
  mrm info --json "$work/$f.mrm" >"$work/$f.json"
  python3 - "$work/$f.mrm" "$work/$f.json" "$corpus/mrm_header/$f" <<'PY'
import json, sys
data, info, stem = open(sys.argv[1], "rb").read(), json.load(open(sys.argv[2])), sys.argv[3]
ends = [c["bytes"] for c in info["checkpoints"]]
for k in (0, 2):
    if k < len(ends): open("%s.prefix%d.mrm" % (stem, k), "wb").write(data[:ends[k]])
if len(ends) > 2:
    open(stem + ".cut.mrm", "wb").write(data[:(ends[1] + ends[2]) // 2])
PY
done
# Base complex seeds: each file's BASE payload, the range-coded K0 of spec/FORMAT.md §15,
# behind the 4 count bytes of fuzz/fuzz_base_complex.cpp (m - 3 and r - 1 as u16, m and r
# from HEAD). Version 2 stores the code as it is, so it is cut out of the file.
for f in cat_1 cat_2 spot_1 spot_05; do
  python3 - "$work/$f.mrm" "$corpus/base_complex/$f.base" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
def varint(b, p):
    v = s = 0
    while True:
        v |= (b[p] & 0x7f) << s; s += 7; p += 1
        if b[p - 1] < 0x80: return v, p
pos, chunks = 12, {}
while pos < len(data):
    n, q = varint(data, pos + 4)
    chunks.setdefault(data[pos:pos + 4], data[q:q + n])
    pos = q + n + 4
head, base = chunks[b"HEAD"], chunks[b"BASE"]
m, q = varint(head, 2)
r, q = varint(head, q)
if m - 3 < 4093 and r - 1 < 8192:
    open(sys.argv[2], "wb").write(struct.pack("<HH", m - 3, r - 1) + base)
PY
done

# Stream seeds: 2 control bytes (fuzz/fuzz_mrm_stream.cpp: the piece sizes' seed) before the file.
for f in "$corpus"/mrm_header/*.mrm; do
  printf '\x5a\x13' | cat - "$f" >"$corpus/mrm_stream/$(basename "$f")"
done

# Decode seeds: 4 control bytes (fuzz/fuzz_mrm_decode.cpp) before the file, one per mode.
for f in "$corpus"/mrm_header/*.mrm; do
  name=$(basename "$f" .mrm)
  printf '\x00\x00\x00\x00' | cat - "$f" >"$corpus/mrm_decode/$name.complete"
  [[ $name == *.prefix* || $name == *.cut ]] && continue
  printf '\x01\x03\x00\x00' | cat - "$f" >"$corpus/mrm_decode/$name.level2"
  printf '\x02\x02\x80\x00' | cat - "$f" >"$corpus/mrm_decode/$name.tolerance"
  printf '\x03\x00\xf4\x01' | cat - "$f" >"$corpus/mrm_decode/$name.faces500"
  printf '\x04\x00\x00\x00' | cat - "$f" >"$corpus/mrm_decode/$name.uniform"
done
# ---- the shared meshes: small files whose licence allows copying (fuzz/README.md) ----
if [ -d "$shared" ]; then
  for f in draco_deg_faces draco_degenerate_mesh draco_isolated_triangles draco_multiple_tetrahedrons \
           draco_non_manifold_wrap draco_test_nm hourglass_ico joined_tetrahedra moebius; do
    seed import_obj "$f.obj" "$shared/$f.obj"
  done
  for f in drc_cube_att drc_cube_att.obj.edgebreaker.cl10.2.2 drc_cube_att.obj.sequential.cl3.2.2 \
           drc_point_cloud_no_qp drc_test_nm.obj.edgebreaker.0.9.1 drc_test_nm.obj.edgebreaker.cl10.2.2 \
           drc_test_nm.obj.sequential.0.9.1; do
    seed import_drc "$f.drc" "$shared/$f.drc"
  done
  seed import_stl soup.stl "$shared/soup.stl"
  seed import_gltf Box.glb "$shared/gltf_Box.glb"
  # The Draco-compressed .gltf samples with their .bin embedded as a data: URI, so that the
  # seed is one self-contained file (the target resolves no external buffers).
  for d in Box_draco:Box Avocado_draco:Avocado; do
    python3 - "$shared/gltf_${d%%:*}/${d##*:}.gltf" "$work/${d##*:}_draco.gltf" <<'PY'
import base64, json, os, sys
src, dst = sys.argv[1], sys.argv[2]
doc = json.load(open(src))
for b in doc.get("buffers", []):
    if "uri" in b and not b["uri"].startswith("data:"):
        raw = open(os.path.join(os.path.dirname(src), b["uri"]), "rb").read()
        b["uri"] = "data:application/octet-stream;base64," + base64.b64encode(raw).decode()
doc.pop("images", None); doc.pop("textures", None); doc.pop("samplers", None)
for m in doc.get("materials", []): m.pop("pbrMetallicRoughness", None); m.pop("normalTexture", None)
json.dump(doc, open(dst, "w"), separators=(",", ":"))
PY
    seed import_gltf "${d##*:}_draco.gltf" "$work/${d##*:}_draco.gltf"
  done
else
  echo "fuzz-corpus: $shared absent; shared-mesh seeds skipped" >&2
fi

# ---- hand-written: syntax the writers never produce ----
cat >"$corpus/import_ply/ascii_quad.ply" <<'END'
ply
format ascii 1.0
comment a quad and a triangle, a colour per vertex and an extra face property
element vertex 5
property float x
property float y
property float z
property uchar red
property uchar green
property uchar blue
element face 2
property list uchar int vertex_indices
property int flags
end_header
0 0 0 255 0 0
1 0 0 0 255 0
1 1 0 0 0 255
0 1 0 10 10 10
0.5 0.5 1 20 20 20
4 0 1 2 3 7
3 0 1 4 0
END
python3 - "$corpus/import_ply/big_endian.ply" <<'PY'
import struct, sys
head = ("ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
        "property double z\nelement face 2\nproperty list uint8 uint32 vertex_indices\nend_header\n")
body = b"".join(struct.pack(">3d", *p) for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)])
body += struct.pack(">B3I", 3, 0, 1, 2) + struct.pack(">B3I", 3, 0, 2, 3)
open(sys.argv[1], "wb").write(head.encode() + body)
PY
cat >"$corpus/import_ply/tristrips_mixed.ply" <<'END'
ply
format ascii 1.0
Created by Blender 247 (no 'comment': skipped with a warning)
comment an octahedron as triangle strips with -1 restarts, and two faces
element vertex 6
property float x
property float y
property float z
element tristrips 2
property list int int vertex_indices
element face 2
property list uchar int vertex_indices
end_header
1 0 0
-1 0 0
0 1 0
0 -1 0
0 0 1
0 0 -1
12 -1 4 1 3 -1 -1 1 2 5 0 3 4
5 3 1 5 -1 2
3 0 2 4
3 2 1 4
END
python3 - "$corpus/import_ply/tristrips_big_endian.ply" <<'PY'
import struct, sys
head = ("ply\nformat binary_big_endian 1.0\nelement vertex 6\nproperty double x\nproperty double y\n"
        "property double z\nelement tristrips 2\nproperty list int16 uint32 vertex_indices\nend_header\n")
body = b"".join(struct.pack(">3d", *p) for p in
                [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)])
for strip in ([0, 2, 4, 1, 3, -1, 1, 2, 5, 0, 3, 4], [-1, 3, 1, 5, -1, -1, 4, 3, -1]):
    body += struct.pack(">h", len(strip)) + b"".join(struct.pack(">I", v & 0xffffffff) for v in strip)
open(sys.argv[1], "wb").write(head.encode() + body)
PY
cat >"$corpus/import_off/comments_colours.off" <<'END'
# a tetrahedron with comments, colours and a quad
OFF
5 3 0
0 0 0
1 0 0 # trailing comment
0 1 0
0 0 1
1 1 1
4 0 1 4 2 255 0 0
3 0 1 3
3 1 2 3 0.5 0.5 0.5 1
END
printf 'COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n' \
  >"$corpus/import_off/coff.off"
cat >"$corpus/import_obj/relative_polygons.obj" <<'END'
# relative indices, v/vt/vn corners, a polygon, groups, materials and lines
mtllib x.mtl
o thing
v 0 0 0
v 1 0 0 1
v 1 1 0 0.5 0.5 0.5
v 0 1 0
vt 0 0
vn 0 0 1
g a b
usemtl m
f -4/1/1 -3/1/1 -2/1/1 -1/1/1
f 1//1 2//1 3//1
l 1 2
p 3
s off
f 4 3 2
END
cat >"$corpus/import_stl/ascii_min.stl" <<'END'
solid tri
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 0 1 0
    endloop
  endfacet
endsolid tri
END

for t in "${targets[@]}"; do
  printf 'fuzz-corpus: %-18s %3d seeds, %6d bytes\n' "$t" "$(ls "$corpus/$t" | wc -l)" \
    "$(cat "$corpus/$t"/* | wc -c)"
done
