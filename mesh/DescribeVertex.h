// How refusal messages name a vertex: its id in the input mesh and its position, so a user
// can find it in a viewer.
#pragma once

#include "mesh/TriangleMesh.h"

#include <sstream>
#include <string>

namespace mrmesh {

inline std::string describeVertex(VertexId inputId, const Vec3& p) {
    std::ostringstream s;
    s.precision(10);
    s << "vertex " << inputId << " (" << p.x << ", " << p.y << ", " << p.z << ")";
    return s.str();
}

} // namespace mrmesh
