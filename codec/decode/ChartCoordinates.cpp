#include "codec/decode/ChartCoordinates.h"

namespace mrmesh::decode {

namespace {

// The midpoint of a and b: their terms merged by base vertex, halved. Two points of one base
// face have at most three distinct base vertices between them.
bool midpoint(const BasePoint& a, const BasePoint& b, BasePoint& m) {
    m = BasePoint{};
    int n = 0;
    for (const BasePoint* p : {&a, &b})
        for (int k = 0; k < 3 && p->vertices[k] != kNone; ++k) {
            int i = 0;
            while (i < n && m.vertices[i] != p->vertices[k]) ++i;
            if (i == n) {
                if (n == 3) return false;
                m.vertices[n++] = p->vertices[k];
            }
            m.weights[i] += 0.5 * p->weights[k];
        }
    return true;
}

} // namespace

format::Status computeBasePoints(const LeanHierarchy& h, int depth, Buffer<BasePoint>& out) {
    out.assign(h.vertexCounts[depth], BasePoint{});
    for (std::uint32_t v = 0; v < h.vertexCounts[0]; ++v) {
        out[v].vertices[0] = v;
        out[v].weights[0] = 1;
    }
    for (int j = 0; j < depth; ++j) {
        const LeanLevel& level = h.levels[j];
        for (std::uint32_t e = 0; e < level.edges.size(); ++e)
            if (!midpoint(out[level.edges[e][0]], out[level.edges[e][1]], out[level.vertexCount + e]))
                return format::Status::failure(format::StatusCode::Invalid,
                                               "an edge of level " + std::to_string(j) +
                                                   " joins points of different base faces");
    }
    return format::Status::success();
}

bool barycentricInFace(const BasePoint& p, const Face& f, double& b1, double& b2) {
    b1 = b2 = 0;
    for (int k = 0; k < 3 && p.vertices[k] != kNone; ++k) {
        if (p.vertices[k] == f[1])
            b1 = p.weights[k];
        else if (p.vertices[k] == f[2])
            b2 = p.weights[k];
        else if (p.vertices[k] != f[0])
            return false;
    }
    return true;
}

} // namespace mrmesh::decode
