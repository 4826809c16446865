// How the commands read a mesh file: readMeshFile, then the reader's warnings (input it
// tolerated although the file breaks its format) on stderr unless --quiet.
#pragma once

#include "cli/Progress.h"
#include "convert/ImportedMesh.h"

#include <string>

namespace mrmesh::cli {

// `progress`, when given, has its open stage closed before a warning so that the warning
// gets a line of its own.
ImportedMesh readInputMesh(const std::string& path, bool quiet, Progress* progress = nullptr);

} // namespace mrmesh::cli
