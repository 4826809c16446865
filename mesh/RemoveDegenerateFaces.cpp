#include "mesh/RemoveDegenerateFaces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace mrmesh {

namespace {

template <class Drop> std::uint64_t removeFacesIf(TriangleMesh& mesh, Drop drop) {
    std::size_t kept = 0;
    for (const Triangle& t : mesh.triangles)
        if (!drop(t)) mesh.triangles[kept++] = t;
    const std::size_t removed = mesh.triangles.size() - kept;
    mesh.triangles.resize(kept);
    return removed;
}

} // namespace

std::uint64_t removeRepeatedIndexFaces(TriangleMesh& mesh) {
    return removeFacesIf(mesh,
                         [](const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; });
}

std::uint64_t removeZeroAreaFaces(TriangleMesh& mesh) {
    using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
    auto point = [&](VertexId v) {
        const Vec3& p = mesh.positions[v];
        return Point(p.x, p.y, p.z);
    };
    return removeFacesIf(
        mesh, [&](const Triangle& t) { return CGAL::collinear(point(t[0]), point(t[1]), point(t[2])); });
}

} // namespace mrmesh
