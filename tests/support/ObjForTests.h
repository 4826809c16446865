// Reads an OBJ with tinyobjloader for the encoder tests (the project's readers live elsewhere).
#pragma once

#include "mesh/TriangleMesh.h"

#include <string>

namespace mrmesh::test {

// Polygons are fan-triangulated by tinyobjloader; throws std::runtime_error when unreadable.
TriangleMesh readObjForTests(const std::string& path);

} // namespace mrmesh::test
