// Retriangulating one face of M around the points and segments that Eck et al. §5.2 cuts
// into it ("we refine M to include the path edges"), so that every path becomes a chain of
// edges of M' while the surface stays exactly M's.
//
// The face is triangulated in its own barycentric frame: corner 0 at (0,0), corner 1 at
// (1,0), corner 2 at (0,1). A point on an edge at a dyadic parameter s (a multiple of 2^-40,
// see dyadicEdgeParameter) then has coordinates (s,0), (1-s,s) or (0,1-s) that are exactly on
// the edge, so the two faces sharing the edge split it identically and no sliver can appear
// between collinear edge points. The frame is an affine image of any planar layout of the face
// (e.g. a harmonic map's), so straight segments there are straight here.
#pragma once

#include "mesh/TriangleMesh.h"

#include <array>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace mrmesh {

// A point to insert, by its vertex id in the mesh being built and its frame coordinates.
struct FramePoint {
    VertexId id = kInvalidId;
    double x = 0, y = 0;
};

// Frame coordinates of the point at parameter s from corner k along edge k (corner k -> k+1).
std::array<double, 2> edgeFramePoint(int k, double s);

// t rounded to a multiple of 2^-bits and kept strictly inside (0, 1), so that 1 - t is exact.
double dyadicEdgeParameter(double t, int bits = 40);

struct FaceRetriangulation {
    std::vector<Triangle> triangles; // counter-clockwise in the frame, i.e. oriented like the face
    std::string problem;             // empty on success
    bool ok() const { return problem.empty(); }
};

// Constrained Delaunay triangulation (in the frame) of the face with corners `corners`, the
// extra points (inside the face or exactly on its edges) and the segments between point ids
// (corners included), which must not cross. Fails when two points coincide, segments cross,
// or a segment passes through another point (it would not be one edge of the result).
FaceRetriangulation retriangulateFace(const std::array<VertexId, 3>& corners,
                                      std::span<const FramePoint> points,
                                      std::span<const std::pair<VertexId, VertexId>> segments);

} // namespace mrmesh
