// The stages of building the base complex and the remesh (Eck et al. §5-7, Colour Plate 1
// (b)-(f)) as coloured meshes for a person to look at: what `remesh --debug-dir` writes as PLY
// files and what `sheet` renders into its panels, coloured the same way for both.
#pragma once

#include "codec/encode/remesh/Remesher.h"
#include "convert/MeshWriters.h"

#include <string>
#include <vector>

namespace mrmesh::cli {

struct DebugStage {
    std::string file;  // e.g. "1b_tiles.ply"
    std::string title; // e.g. "Voronoi-like tiles"
    ColoredMesh mesh;
};

// In order: (b) tiles, (c) initial paths over the tiles, (d) straightened paths over the
// parametrization's regions, (e) the base mesh, (f) the remesh, its faces coloured by base face.
std::vector<DebugStage> debugStages(const RemeshResult& r);

} // namespace mrmesh::cli
