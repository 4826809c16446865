// Polygons of the plain formats become triangle fans around their first corner. A fan is
// exact for convex polygons, which is what scanners and modellers write; a concave polygon
// may get overlapping triangles, which the cleaning and encoder checks report.
#pragma once

#include "mesh/TriangleMesh.h"

#include <span>
#include <vector>

namespace mrmesh {

inline void appendFan(std::vector<Triangle>& triangles, std::span<const VertexId> corners) {
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
        triangles.push_back({corners[0], corners[i], corners[i + 1]});
}

} // namespace mrmesh
