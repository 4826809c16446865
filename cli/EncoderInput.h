// The input of the commands that remesh (`remesh`, `encode`): read, cleaned as the encoder
// needs it, and measured, with one set of messages for both.
#pragma once

#include "cli/Progress.h"
#include "mesh/TriangleMesh.h"

#include <string>

namespace mrmesh::cli {

struct EncoderInput {
    TriangleMesh mesh; // cleaned
    double diagonal = 0;
    double cleanSeconds = 0;
};

// Error(Mesh) when cleaning refuses the mesh or its diagonal overflows double.
EncoderInput readEncoderInput(const std::string& path, Progress& progress);

} // namespace mrmesh::cli
