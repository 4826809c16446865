#include "measure/DistanceToSurface.h"

#include "mesh/Error.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>

namespace mrmesh {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using CgalTriangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<CgalTriangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point toPoint(const Vec3& v) {
    return {v.x, v.y, v.z};
}

} // namespace

std::vector<FaceId> measuredSurfaceFaces(const TriangleMesh& mesh, const std::string& name) {
    using Exact = CGAL::Exact_predicates_inexact_constructions_kernel;
    std::vector<FaceId> faces;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const Triangle& t = mesh.triangles[f];
        for (VertexId v : t) {
            if (v >= mesh.positions.size())
                throwMeshError(name + ": triangle " + std::to_string(f) + " references missing vertex " +
                               std::to_string(v));
            if (!isFinite(mesh.positions[v]))
                throwMeshError(name + ": vertex " + std::to_string(v) + " has a non-finite position");
        }
        const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
        // The filtered predicate is exact, so rounding can neither hide a sliver nor invent one.
        if (!CGAL::collinear(Exact::Point_3(a.x, a.y, a.z), Exact::Point_3(b.x, b.y, b.z),
                             Exact::Point_3(c.x, c.y, c.z)))
            faces.push_back(FaceId(f));
    }
    if (faces.empty()) throwMeshError(name + ": no triangle with nonzero area");
    return faces;
}

struct DistanceToSurface::Impl {
    std::vector<CgalTriangle> triangles; // the tree refers into this vector: never resized
    std::vector<FaceId> faceOf;          // tree triangle index -> mesh face
    Tree tree;
};

DistanceToSurface::DistanceToSurface(const TriangleMesh& mesh, const std::string& name)
    : impl_(std::make_unique<Impl>()) {
    impl_->faceOf = measuredSurfaceFaces(mesh, name);
    impl_->triangles.reserve(impl_->faceOf.size());
    for (FaceId f : impl_->faceOf) {
        const Triangle& t = mesh.triangles[f];
        impl_->triangles.emplace_back(toPoint(mesh.positions[t[0]]), toPoint(mesh.positions[t[1]]),
                                      toPoint(mesh.positions[t[2]]));
    }
    impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
    // Both structures are otherwise built lazily by the first query; building them here
    // makes every later query a pure read, which is what lets threads share the tree.
    impl_->tree.build();
    impl_->tree.accelerate_distance_queries();
}

DistanceToSurface::~DistanceToSurface() = default;
DistanceToSurface::DistanceToSurface(DistanceToSurface&&) noexcept = default;
DistanceToSurface& DistanceToSurface::operator=(DistanceToSurface&&) noexcept = default;

DistanceToSurface::Closest DistanceToSurface::closest(const Vec3& query) const {
    const Point q = toPoint(query);
    const auto [point, it] = impl_->tree.closest_point_and_primitive(q);
    // The tree finds its point by projecting onto the supporting plane, which loses accuracy
    // on needle-shaped triangles. CGAL's point-triangle distance works from edge tests and is
    // the more accurate of the two there; both are distances to points of the surface, so
    // the smaller one is the better estimate of the minimum.
    const double viaPoint = CGAL::squared_distance(q, point);
    const double viaTriangle = CGAL::squared_distance(q, *it);
    const std::size_t index = std::size_t(it - impl_->triangles.cbegin());
    return {Vec3{point.x(), point.y(), point.z()}, std::min(viaPoint, viaTriangle), impl_->faceOf[index]};
}

const std::vector<FaceId>& DistanceToSurface::faces() const {
    return impl_->faceOf;
}

double DistanceToSurface::distance(const Vec3& query) const {
    return std::sqrt(squaredDistance(query));
}

} // namespace mrmesh
