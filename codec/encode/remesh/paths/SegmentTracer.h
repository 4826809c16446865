// Tracing a straight segment of the parameter plane across a harmonic map's image
// triangulation, so that its preimage h^-1(L) can be cut into the surface (Eck et al. §5.2:
// the lines L_ij from a polygon's centroid to the midpoints of its sides, and the diagonals
// of §5.2's straightening quadrilaterals, become paths on M; "we refine M to include the
// path edges").
#pragma once

#include "codec/encode/remesh/maps/DiskPatch.h"
#include "codec/encode/remesh/maps/Vec2.h"
#include "codec/encode/remesh/paths/PlanarLocator.h"

#include <array>
#include <optional>
#include <vector>

namespace mrmesh {

struct PathCrossing {
    enum class Kind { Edge, Vertex };
    Kind kind = Kind::Edge;
    // Edge: the crossed edge's endpoints; Vertex: a is the vertex passed, b is kInvalidId.
    VertexId a = kInvalidId, b = kInvalidId;
    double edgeParameter = 0;    // Edge: the crossing is (1 - t) a + t b, t in [0, 1]
    double segmentParameter = 0; // position along the segment, 0 at its start, 1 at its end
    Vec2 uv;                     // the crossing in the plane
    Vec3 point;                  // and on the surface
};

struct TracedSegment {
    // Every place the segment meets the mesh's edges or vertices, ordered along it. A vertex on
    // the segment is one Vertex crossing, never edge crossings at its edges; a segment running
    // along a mesh edge gives the Vertex crossings at its ends only. Endpoints that lie on an
    // edge or vertex are included (segmentParameter 0 or 1), endpoints inside faces are not.
    std::vector<PathCrossing> crossings;
    std::vector<FaceId> faces; // faces whose interior the segment passes through, in order
    std::optional<PlanarLocation> start, end;
    // False when the start is outside the triangulation or the segment leaves it.
    bool complete = false;
};

class SegmentTracer {
  public:
    // uv: the image of every patch vertex (an embedding, e.g. HarmonicMapResult::uv).
    SegmentTracer(const DiskPatch& patch, std::vector<Vec2> uv, PlanarLocatorOptions options = {});

    TracedSegment trace(const Vec2& from, const Vec2& to) const;
    const PlanarLocator& locator() const { return locator_; }

  private:
    std::vector<Vec3> positions_;
    PlanarLocator locator_;
    std::vector<std::array<FaceId, 3>> neighbour_; // across edge k (corner k -> k+1)
    std::vector<std::uint32_t> vertexFaceStart_;
    std::vector<FaceId> vertexFaces_;
};

} // namespace mrmesh
