// Cutting straight lines of a harmonic map's parameter plane into the surface (Eck et al.
// §5.2): the paths h_i^-1(L_ij) of the initial Delaunay triangulation and the straightened
// edges, the preimages of quadrilateral diagonals, become chains of edges of M' ("we refine M
// to include the path edges").
//
// Each line is traced across the image triangulation (SegmentTracer); the crossings become
// new vertices on the patch's edges (or existing vertices), a start or end inside a face a new
// vertex there, and every face the line passes is retriangulated around its pieces
// (FaceRetriangulation). Geometry is unchanged: new vertices lie on the patch's edges and faces.
//
// Snapping: a crossing within snapFraction of an edge's length from a vertex moves onto that
// vertex, so that no sliver is made, but only when this cannot make two paths touch or cross:
// the vertex must be interior to the patch (the patch boundary holds other paths), used by no
// other line, and the crossing must be the one nearest that vertex on its edge. Moving an
// end of a chord of a face along the face's boundary, past no other chord end, keeps chords
// disjoint. Lines may share their start (a tile's centroid) or end, and meet nowhere else.
#pragma once

#include "codec/encode/remesh/maps/DiskPatch.h"
#include "codec/encode/remesh/maps/Vec2.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrmesh {

struct PlanarLine {
    Vec2 from, to;
};

struct PathInsertionOptions {
    double snapFraction = 0.05;
    // An end inside a face closer than this (in barycentric coordinates) to one of its edges
    // is moved towards the face's centre first, so that it makes no sliver.
    double minEndBarycentric = 1e-3;
    int dyadicBits = 40; // edge parameters are multiples of 2^-dyadicBits (FaceRetriangulation.h)
};

struct PathInsertion {
    std::vector<Vec3> positions;              // the patch's vertices, then the new ones
    std::vector<Triangle> triangles;          // the refined patch, oriented like it
    std::vector<FaceId> parentFace;           // per triangle: the patch face it lies in
    std::vector<std::vector<VertexId>> paths; // per line: its chain of vertices, from -> to
    std::uint32_t snapped = 0;                // crossings moved onto vertices
    std::uint32_t retriangulatedFaces = 0;
    std::string problem; // empty on success
    bool ok() const { return problem.empty(); }
};

// uv must embed the patch (a harmonic map's image). Lines with equal `from` (or `to`) share
// that point. Every line must start and end inside the image (on the boundary is allowed).
PathInsertion insertPlanarLines(const DiskPatch& patch, const std::vector<Vec2>& uv,
                                std::span<const PlanarLine> lines, const PathInsertionOptions& options = {});

} // namespace mrmesh
