#include "mesh/HalfedgeMesh.h"

#include "mesh/Error.h"

#include <algorithm>
#include <string>

namespace mrmesh {

namespace {

std::string edgeName(const TriangleMesh& m, VertexId a, VertexId b) {
    auto pos = [&](VertexId v) {
        const Vec3& p = m.positions[v];
        return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")";
    };
    return "edge " + std::to_string(a) + "-" + std::to_string(b) + " at " + pos(a) + "-" + pos(b);
}

} // namespace

HalfedgeMesh::HalfedgeMesh(const TriangleMesh& mesh) : triangles_(mesh.triangles) {
    const std::size_t nv = mesh.positions.size();
    const std::size_t nh = 3 * triangles_.size();
    if (nh >= kInvalidId) throwMeshError("mesh has too many faces for 32-bit halfedge ids");

    // Opposites by sorting halfedges on their undirected edge: O(n log n) whatever the
    // valences (a scan of each vertex's row would be quadratic at a hub of a huge fan).
    struct Key {
        VertexId lo, hi;
        HalfedgeId h;
        bool operator<(const Key& o) const {
            return lo != o.lo ? lo < o.lo : (hi != o.hi ? hi < o.hi : h < o.h);
        }
    };
    std::vector<Key> keys(nh);
    for (HalfedgeId h = 0; h < nh; ++h) {
        VertexId a = from(h), b = to(h);
        if (a >= nv || b >= nv)
            throwMeshError("face " + std::to_string(h / 3) + " refers to a vertex beyond " +
                           std::to_string(nv));
        if (a == b)
            throwMeshError("degenerate face " + std::to_string(h / 3) + " repeats vertex " +
                           std::to_string(a));
        keys[h] = {std::min(a, b), std::max(a, b), h};
    }
    std::sort(keys.begin(), keys.end());
    opposite_.assign(nh, kInvalidId);
    for (std::size_t i = 0; i < nh;) {
        std::size_t j = i;
        while (j < nh && keys[j].lo == keys[i].lo && keys[j].hi == keys[i].hi) ++j;
        if (j - i > 2) throwMeshError(edgeName(mesh, keys[i].lo, keys[i].hi) + " has more than two faces");
        if (j - i == 2) {
            HalfedgeId g = keys[i].h, h = keys[i + 1].h;
            if (from(g) == from(h))
                throwMeshError(edgeName(mesh, keys[i].lo, keys[i].hi) +
                               " is used twice in the same direction (inconsistently oriented)");
            opposite_[g] = h;
            opposite_[h] = g;
        }
        i = j;
    }

    // Outgoing halfedges of every vertex in compressed rows, for the fan check below.
    std::vector<std::uint32_t> rowStart(nv + 1, 0);
    for (HalfedgeId h = 0; h < nh; ++h) ++rowStart[from(h) + 1];
    for (std::size_t v = 0; v < nv; ++v) rowStart[v + 1] += rowStart[v];
    std::vector<HalfedgeId> outgoing(nh);
    {
        std::vector<std::uint32_t> fill(rowStart.begin(), rowStart.end() - 1);
        for (HalfedgeId h = 0; h < nh; ++h) outgoing[fill[from(h)]++] = h;
    }

    // One outgoing halfedge per vertex, the boundary one where there is one; then every
    // outgoing halfedge must be reached by turning around the vertex, else it has several fans.
    vertexHalfedge_.assign(nv, kInvalidId);
    for (VertexId v = 0; v < nv; ++v) {
        std::uint32_t count = rowStart[v + 1] - rowStart[v];
        if (count == 0) continue;
        HalfedgeId start = outgoing[rowStart[v]];
        for (std::uint32_t i = rowStart[v]; i < rowStart[v + 1]; ++i)
            if (opposite_[outgoing[i]] == kInvalidId) {
                if (opposite_[start] == kInvalidId && start != outgoing[i])
                    throwMeshError("vertex " + std::to_string(v) +
                                   " is on two boundary fans (non-manifold vertex)");
                start = outgoing[i];
            }
        vertexHalfedge_[v] = start;
        std::uint32_t reached = 0;
        forEachOutgoing(v, [&](HalfedgeId) { ++reached; });
        if (reached != count)
            throwMeshError("vertex " + std::to_string(v) +
                           " joins several fans of faces (non-manifold vertex)");
    }

    faceComponent_.assign(triangles_.size(), kInvalidId);
    std::vector<FaceId> stack;
    for (FaceId seed = 0; seed < triangles_.size(); ++seed) {
        if (faceComponent_[seed] != kInvalidId) continue;
        faceComponent_[seed] = componentCount_;
        stack.push_back(seed);
        while (!stack.empty()) {
            FaceId f = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                HalfedgeId o = opposite_[faceHalfedge(f, k)];
                if (o != kInvalidId && faceComponent_[face(o)] == kInvalidId) {
                    faceComponent_[face(o)] = componentCount_;
                    stack.push_back(face(o));
                }
            }
        }
        ++componentCount_;
    }
}

std::uint32_t HalfedgeMesh::valence(VertexId v) const {
    std::uint32_t n = 0;
    forEachOutgoing(v, [&](HalfedgeId) { ++n; });
    return n + (isBoundaryVertex(v) ? 1 : 0);
}

HalfedgeId HalfedgeMesh::nextBoundaryHalfedge(HalfedgeId h) const {
    // Turn clockwise around to(h) through the faces until the outgoing halfedge has no opposite.
    HalfedgeId g = next(h);
    while (opposite_[g] != kInvalidId) g = next(opposite_[g]);
    return g;
}

std::vector<std::vector<HalfedgeId>> HalfedgeMesh::boundaryLoops() const {
    std::vector<std::vector<HalfedgeId>> loops;
    std::vector<bool> seen(opposite_.size(), false);
    for (HalfedgeId h = 0; h < opposite_.size(); ++h) {
        if (opposite_[h] != kInvalidId || seen[h]) continue;
        std::vector<HalfedgeId> loop;
        HalfedgeId g = h;
        do {
            seen[g] = true;
            loop.push_back(g);
            g = nextBoundaryHalfedge(g);
        } while (g != h && !seen[g]);
        loops.push_back(std::move(loop));
    }
    return loops;
}

} // namespace mrmesh
