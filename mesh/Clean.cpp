// The orchestration of cleanMesh; each step's rule is documented in its own header:
// WeldVertices.h (2, 3), RemoveDegenerateFaces.h (4, 5), RemoveDuplicateFaces.h (6),
// RepairNonManifold.h and PairFacesAtEdges.h (7, 8), OrientFaces.h (9). Vertex ids keep their input meaning
// until the final compaction, which is why messages can name input vertices.
#include "mesh/Clean.h"

#include "mesh/EdgeIncidence.h"
#include "mesh/Error.h"
#include "mesh/OrientFaces.h"
#include "mesh/RemoveDegenerateFaces.h"
#include "mesh/RemoveDuplicateFaces.h"
#include "mesh/RepairNonManifold.h"
#include "mesh/WeldVertices.h"

#include <numeric>
#include <optional>

namespace mrmesh {

namespace {

// Steps 1 and the index check: both would make every later step meaningless.
std::vector<char> referencedVertices(const TriangleMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max() / 3)
        throwMeshError("too many faces (" + std::to_string(mesh.triangles.size()) + ")");
    std::vector<char> referenced(n, 0);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        for (VertexId v : mesh.triangles[f]) {
            if (v >= n)
                throwMeshError("face " + std::to_string(f) + " references vertex " + std::to_string(v) +
                               " but the mesh has " + std::to_string(n) + " vertices");
            referenced[v] = 1;
        }
    for (std::size_t v = 0; v < n; ++v)
        if (referenced[v] && !isFinite(mesh.positions[v]))
            throwMeshError("vertex " + std::to_string(v) + " has a non-finite coordinate");
    return referenced;
}

// Step 10. Returns the number of vertices no face uses.
std::uint64_t compactVertices(TriangleMesh& mesh) {
    std::vector<VertexId> newId(mesh.positions.size(), kInvalidId);
    for (const Triangle& t : mesh.triangles)
        for (VertexId v : t) newId[v] = 0;
    VertexId next = 0;
    for (std::size_t v = 0; v < newId.size(); ++v)
        if (newId[v] == 0) {
            newId[v] = next;
            mesh.positions[next++] = mesh.positions[v];
        }
    const std::uint64_t dropped = mesh.positions.size() - next;
    mesh.positions.resize(next);
    for (Triangle& t : mesh.triangles)
        for (VertexId& v : t) v = newId[v];
    return dropped;
}

} // namespace

TriangleMesh cleanMesh(const TriangleMesh& input, const CleanOptions& options, CleanReport& report) {
    report = CleanReport{};
    TriangleMesh mesh = input;
    std::vector<char> referenced = referencedVertices(mesh);

    report.weldedExact = weldExactDuplicates(mesh, referenced);
    if (options.weldTolerance > 0) {
        // Vertices already merged must not take part again: they would be counted twice.
        std::vector<char> representatives(referenced.size(), 0);
        for (const Triangle& t : mesh.triangles)
            for (VertexId v : t) representatives[v] = 1;
        report.weldedTolerance = weldWithinTolerance(mesh, representatives, options.weldTolerance);
    }

    report.degenerateFaces = removeRepeatedIndexFaces(mesh);
    report.zeroAreaFaces = removeZeroAreaFaces(mesh);
    report.duplicateFaces = removeDuplicateFaces(mesh);

    std::vector<VertexId> inputId(mesh.positions.size());
    std::iota(inputId.begin(), inputId.end(), VertexId(0));
    std::optional<EdgeIncidence> edges(std::in_place, mesh.triangles, mesh.positions.size());
    const NonManifoldRepair nm = repairNonManifold(mesh, *edges, inputId, options.repairNonManifold);
    report.nonManifoldEdges = nm.nonManifoldEdges;
    report.detachedFaces = nm.detachedFaces;
    report.addedEdges = nm.addedEdges;
    report.isolatedFaces = nm.isolatedFaces;
    report.nonManifoldVertices = nm.nonManifoldVertices;
    report.addedVertices = nm.addedVertices;
    if (!options.repairNonManifold && !nm.firstProblem.empty()) report.refusal = nm.firstProblem;

    // The split renames corners, so the incidence is rebuilt only when it split anything.
    if (nm.addedVertices > 0) edges.emplace(mesh.triangles, mesh.positions.size());
    const Orientation orientation = orientFaces(mesh, *edges, inputId, options.orientOutward);
    report.flippedFaces = orientation.flippedFaces;
    report.invertedComponents = orientation.invertedComponents;
    report.orientable = orientation.orientable;
    if (report.refusal.empty()) report.refusal = orientation.firstProblem;

    // Welded vertices are unreferenced now too, but they were already counted as welded.
    report.unreferencedVertices = compactVertices(mesh) - report.weldedExact - report.weldedTolerance;
    if (mesh.triangles.empty()) report.refusal = "no faces left after cleaning";
    return mesh;
}

} // namespace mrmesh
