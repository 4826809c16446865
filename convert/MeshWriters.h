// In-memory encoders behind writeMeshFile(), also used by the tests to build files.
#pragma once

#include "mesh/TriangleMesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace mrmesh {

// Coordinates are written in the shortest form that reads back to the same double (the
// guarantee of %.17g, in fewer characters); faces 1-based.
std::vector<std::uint8_t> encodeObj(const TriangleMesh& mesh);
// binary_little_endian with double x, y, z (exact round trip), uchar counts and uint indices.
std::vector<std::uint8_t> encodePly(const TriangleMesh& mesh);
// ascii OFF, coordinates as in encodeObj.
std::vector<std::uint8_t> encodeOff(const TriangleMesh& mesh);

using Rgb = std::array<std::uint8_t, 3>;

// A mesh for a person to look at (the remesher's --debug-dir stages): per-face colours and
// optional coloured line segments, as binary PLY with "face" and "edge" elements that
// MeshLab and CloudCompare display. Positions are float: these files are for viewing.
struct ColoredMesh {
    TriangleMesh mesh;
    std::vector<Rgb> faceColors;                // one per triangle, or empty (grey)
    std::vector<std::array<VertexId, 2>> edges; // segments between mesh vertices
    std::vector<Rgb> edgeColors;                // one per edge, or empty (black)
};
std::vector<std::uint8_t> encodeColoredPly(const ColoredMesh& mesh);

// Well-separated colours for ids 0, 1, 2, ... (golden-ratio hue steps).
Rgb paletteColor(std::uint32_t index);

} // namespace mrmesh
