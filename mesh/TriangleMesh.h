// The indexed triangle mesh every importer produces and the encoder consumes.
//
// Positions are double: readers convert float inputs exactly, and the encoder's harmonic
// maps and exact error bounds need more than float's 24 bits when a scan is far from the
// origin. The decoder core has its own float buffers and does not depend on this type.
#pragma once

#include "Vec3.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace mrmesh {

using VertexId = std::uint32_t;
using FaceId = std::uint32_t;
inline constexpr std::uint32_t kInvalidId = std::numeric_limits<std::uint32_t>::max();

using Triangle = std::array<VertexId, 3>;

struct TriangleMesh {
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t faceCount() const { return triangles.size(); }
};

struct BoundingBox {
    Vec3 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity()};
    Vec3 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
             -std::numeric_limits<double>::infinity()};

    bool empty() const { return !(min.x <= max.x); }
    double diagonal() const { return empty() ? 0.0 : norm(max - min); }
    void add(const Vec3& p) {
        for (int i = 0; i < 3; ++i) {
            if (p[i] < min[i]) min[i] = p[i];
            if (p[i] > max[i]) max[i] = p[i];
        }
    }
};

// Bounding box of the referenced vertices only: unreferenced ones do not belong to the surface.
BoundingBox surfaceBoundingBox(const TriangleMesh& mesh);

} // namespace mrmesh
