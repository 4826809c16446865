// Constrained retriangulation of one face in its barycentric frame (Eck et al. §5.2, the
// refinement of M along the Delaunay paths).
#include "codec/encode/remesh/paths/FaceRetriangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <unordered_map>

namespace mrmesh {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexId, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Crossing constraints are a bug upstream (paths that cross); CGAL then throws instead of
// constructing an intersection point.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;

} // namespace

std::array<double, 2> edgeFramePoint(int k, double s) {
    switch (k) {
    case 0:
        return {s, 0.0};
    case 1:
        return {1.0 - s, s};
    default:
        return {0.0, 1.0 - s};
    }
}

double dyadicEdgeParameter(double t, int bits) {
    const double scale = std::ldexp(1.0, bits);
    double r = std::round(t * scale);
    r = std::min(std::max(r, 1.0), scale - 1.0);
    return r / scale;
}

FaceRetriangulation retriangulateFace(const std::array<VertexId, 3>& corners,
                                      std::span<const FramePoint> points,
                                      std::span<const std::pair<VertexId, VertexId>> segments) {
    FaceRetriangulation out;
    Cdt cdt;
    std::unordered_map<VertexId, Cdt::Vertex_handle> handle;
    handle.reserve(points.size() + 3);
    const double corner[3][2] = {{0, 0}, {1, 0}, {0, 1}};
    for (int k = 0; k < 3 && out.ok(); ++k) {
        Cdt::Vertex_handle v = cdt.insert(Kernel::Point_2(corner[k][0], corner[k][1]));
        v->info() = corners[k];
        handle[corners[k]] = v;
    }
    for (const FramePoint& p : points) {
        if (!out.ok()) break;
        // Edge points are exactly on the edges (dyadic parameters), so this test is exact for them.
        if (!(p.x >= 0 && p.y >= 0 && p.x + p.y <= 1)) {
            out.problem = "point " + std::to_string(p.id) + " lies outside the face";
            break;
        }
        if (handle.count(p.id)) {
            out.problem = "point " + std::to_string(p.id) + " is given twice";
            break;
        }
        const std::size_t before = cdt.number_of_vertices();
        Cdt::Vertex_handle v = cdt.insert(Kernel::Point_2(p.x, p.y));
        if (cdt.number_of_vertices() == before) {
            out.problem =
                "point " + std::to_string(p.id) + " coincides with point " + std::to_string(v->info());
            break;
        }
        v->info() = p.id;
        handle[p.id] = v;
    }
    if (!out.ok()) return out;
    try {
        for (const auto& [a, b] : segments) {
            auto ia = handle.find(a), ib = handle.find(b);
            if (ia == handle.end() || ib == handle.end()) {
                out.problem = "a segment ends at a point of another face";
                return out;
            }
            if (a == b) continue;
            cdt.insert_constraint(ia->second, ib->second);
        }
    } catch (const std::exception&) {
        out.problem = "two path segments cross inside a face";
        return out;
    }
    for (const auto& [a, b] : segments) {
        if (a == b) continue;
        Cdt::Face_handle f;
        int i = 0;
        if (!cdt.is_edge(handle[a], handle[b], f, i)) {
            out.problem = "the segment " + std::to_string(a) + "-" + std::to_string(b) +
                          " passes through another point";
            return out;
        }
    }
    // All points are in the closed triangle, so the convex hull is the face itself and every
    // finite face of the triangulation belongs to it.
    out.triangles.reserve(cdt.number_of_faces());
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
        out.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    return out;
}

} // namespace mrmesh
