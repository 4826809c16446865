// What every importer returns: the triangles as stored (polygons triangulated, nothing
// welded or removed) plus the counts a user sees in `mrmesh check` before cleaning.
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh {

struct ImportedMesh {
    TriangleMesh mesh;              // positions as stored, triangles after triangulation
    std::uint64_t verticesRead = 0; // vertices as stored in the file
    std::uint64_t facesRead = 0;    // faces as stored (polygons count once)
    std::string format;             // e.g. "obj", "ply binary_little_endian", "glb", "drc"
    std::vector<std::string> notes; // what was ignored or converted, for the report
};

} // namespace mrmesh
