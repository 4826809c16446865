// The input of the commands that remesh (`remesh`, `encode`, `sheet`): read, then cleaned
// and measured by api/EncoderInput.h, with one set of messages for all.
#pragma once

#include "api/EncoderInput.h"
#include "cli/Progress.h"

#include <string>

namespace mrmesh::cli {

// Error(Mesh) when cleaning refuses the mesh or its diagonal overflows double.
// The input positional's help, shared by remesh and encode.
inline constexpr const char* kEncoderInputHelp =
    "Input mesh: .obj .ply .off .stl .gltf .glb .drc. A glTF's triangle primitives of the default scene are "
    "merged into one mesh with the node transforms applied; materials, UVs and colours are not carried";

// The reader's warnings go to stderr unless `quiet`.
EncoderInput readEncoderInput(const std::string& path, Progress& progress, bool quiet);

} // namespace mrmesh::cli
