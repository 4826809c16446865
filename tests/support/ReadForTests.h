// Reads a mesh file the way the encoder will get it: the project's reader, then cleaning.
#pragma once

#include "mesh/TriangleMesh.h"

#include <string>

namespace mrmesh::test {

// Throws mrmesh::Error when the file cannot be read or cleaning refuses the mesh.
TriangleMesh readCleanMesh(const std::string& path);

} // namespace mrmesh::test
