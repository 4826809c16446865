// The mesh the encoder takes: cleaned as mesh/Clean.h does with its defaults (the same for
// `mrmesh encode`, `mrmesh remesh`, mrmesh::encode and Python's mrmesh.load), and measured.
#pragma once

#include "mesh/TriangleMesh.h"

#include <string>

namespace mrmesh {

struct EncoderInput {
    TriangleMesh mesh; // cleaned
    double diagonal = 0;
    double cleanSeconds = 0;
};

// Error(Mesh) "WHAT: ..." when cleaning refuses the mesh or its diagonal overflows double;
// Error(Mesh) from cleanMesh for non-finite coordinates and out-of-range indices.
EncoderInput prepareEncoderInput(const TriangleMesh& raw, const std::string& what);

} // namespace mrmesh
