#include "mesh/OrientFaces.h"

#include "mesh/DescribeVertex.h"

#include <utility>

namespace mrmesh {

namespace {

void flip(Triangle& t) {
    std::swap(t[1], t[2]);
}

// Six times the signed volume. Measured from a vertex of the component rather than the
// origin, so that a scan far from the origin does not lose its digits to cancellation.
double signedVolume6(const TriangleMesh& mesh, const std::vector<FaceId>& faces) {
    const Vec3 origin = mesh.positions[mesh.triangles[faces[0]][0]];
    double sum = 0;
    for (FaceId f : faces) {
        const Triangle& t = mesh.triangles[f];
        const Vec3 a = mesh.positions[t[0]] - origin, b = mesh.positions[t[1]] - origin,
                   c = mesh.positions[t[2]] - origin;
        sum += dot(a, cross(b, c));
    }
    return sum;
}

} // namespace

Orientation orientFaces(TriangleMesh& mesh, const EdgeIncidence& edges, const std::vector<VertexId>& inputId,
                        bool outward) {
    Orientation result;
    std::vector<Triangle>& t = mesh.triangles;
    std::vector<char> visited(t.size(), 0), flipped(t.size(), 0);
    std::vector<FaceId> component; // doubles as the breadth-first queue
    for (FaceId seed = 0; seed < t.size(); ++seed) {
        if (visited[seed]) continue;
        component.clear();
        component.push_back(seed);
        visited[seed] = 1;
        bool closed = true;
        VertexId contradiction = kInvalidId;
        for (std::size_t next = 0; next < component.size(); ++next) {
            const FaceId f = component[next];
            for (std::uint32_t h = 3 * f; h < 3 * f + 3; ++h) {
                auto hs = edges.halfEdges(edges.edgeOf(h));
                if (hs.size() != 2) {
                    closed = false;
                    continue;
                }
                const std::uint32_t other = hs[0] == h ? hs[1] : hs[0];
                const FaceId g = other / 3;
                const bool sameDirection = halfEdgeFrom(t, h) == halfEdgeFrom(t, other);
                const char want = char(flipped[f] ^ sameDirection);
                if (!visited[g]) {
                    visited[g] = 1;
                    flipped[g] = want;
                    component.push_back(g);
                } else if (flipped[g] != want && contradiction == kInvalidId) {
                    contradiction = halfEdgeFrom(t, h);
                }
            }
        }
        const std::uint64_t k = result.components++;
        if (contradiction != kInvalidId) {
            if (result.orientable)
                result.firstProblem = "non-orientable surface (e.g. a M\u00f6bius strip): component " +
                                      std::to_string(k) + ", near " +
                                      describeVertex(inputId[contradiction], mesh.positions[contradiction]);
            result.orientable = false;
            continue;
        }
        std::size_t count = 0;
        for (FaceId f : component) count += flipped[f];
        const bool invert = 2 * count > component.size();
        for (FaceId f : component)
            if (bool(flipped[f]) != invert) flip(t[f]);
        result.flippedFaces += invert ? component.size() - count : count;
        if (outward && closed && signedVolume6(mesh, component) < 0) {
            for (FaceId f : component) flip(t[f]);
            ++result.invertedComponents;
        }
    }
    return result;
}

} // namespace mrmesh
