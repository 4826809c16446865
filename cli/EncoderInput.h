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
// The input positional's help, shared by remesh and encode.
inline constexpr const char* kEncoderInputHelp =
    "Input mesh: .obj .ply .off .stl .gltf .glb .drc. A glTF's triangle primitives of the default scene are "
    "merged into one mesh with the node transforms applied; materials, UVs and colours are not carried";

// The reader's warnings go to stderr unless `quiet`.
EncoderInput readEncoderInput(const std::string& path, Progress& progress, bool quiet);

} // namespace mrmesh::cli
