// In-memory encoders behind writeMeshFile(), also used by the tests to build files.
#pragma once

#include "mesh/TriangleMesh.h"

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

} // namespace mrmesh
