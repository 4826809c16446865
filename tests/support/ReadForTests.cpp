#include "support/ReadForTests.h"

#include "convert/MeshIO.h"
#include "mesh/Clean.h"
#include "mesh/Error.h"

namespace mrmesh::test {

TriangleMesh readCleanMesh(const std::string& path) {
    CleanReport report;
    TriangleMesh mesh = cleanMesh(readMeshFile(path).mesh, CleanOptions{}, report);
    if (!report.refusal.empty()) throwMeshError(path + ": " + report.refusal);
    return mesh;
}

} // namespace mrmesh::test
