// What every importer returns: the triangles as stored (polygons triangulated, nothing
// welded or removed) plus the counts a user sees in `mrmesh check` before cleaning.
#pragma once

#include "mesh/TriangleMesh.h"

#include <array>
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
    // What the reader tolerated although the file breaks its format (a PLY header line that is
    // no keyword): "FILE: line N: WHAT", escaped. The CLI prints them on stderr unless --quiet.
    std::vector<std::string> warnings;

    // For viewing only (`mrmesh render`), from PLY files that carry them, such as the stages of
    // `mrmesh remesh --debug-dir`; empty otherwise, and ignored by everything that processes
    // the mesh (the notes still report them as ignored). faceColors: one per triangle (a
    // polygon's colour on each of its fan triangles), when the face element has red, green
    // and blue. edges: the "edge" element's vertex1-vertex2 segments that name existing
    // vertices; edgeColors one per edge when the edge element has red, green and blue.
    std::vector<std::array<std::uint8_t, 3>> faceColors;
    std::vector<std::array<VertexId, 2>> edges;
    std::vector<std::array<std::uint8_t, 3>> edgeColors;
};

} // namespace mrmesh
