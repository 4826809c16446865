// Placeholder so the CLI links on the `compare` branch, where the readers are not built.
// The merger deletes this file when the real readMeshFile arrives.
#include "convert/MeshIO.h"

#include "mesh/Error.h"

namespace mrmesh {

ImportedMesh readMeshFile(const std::string& path) {
    throw Error(ErrorKind::Io, path + ": not built on this branch");
}

} // namespace mrmesh
