#include "cli/ReadInput.h"

#include "convert/MeshIO.h"

#include <cstdio>

namespace mrmesh::cli {

ImportedMesh readInputMesh(const std::string& path, bool quiet, Progress* progress) {
    ImportedMesh mesh = readMeshFile(path);
    if (quiet || mesh.warnings.empty()) return mesh;
    if (progress) progress->done();
    for (const std::string& w : mesh.warnings) std::fprintf(stderr, "mrmesh: warning: %s\n", w.c_str());
    return mesh;
}

} // namespace mrmesh::cli
