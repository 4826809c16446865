#include "TriangleMesh.h"

namespace mrmesh {

BoundingBox surfaceBoundingBox(const TriangleMesh& mesh) {
    BoundingBox box;
    for (const Triangle& t : mesh.triangles)
        for (VertexId v : t)
            if (v < mesh.positions.size()) box.add(mesh.positions[v]);
    return box;
}

} // namespace mrmesh
