#include "mesh/Topology.h"

#include "mesh/UnionFind.h"

#include <algorithm>
#include <numeric>

namespace mrmesh {

namespace {

// One face corner's edge, sorted so that equal undirected edges are adjacent.
struct EdgeUse {
    VertexId lo, hi;
    FaceId face;
    bool forward; // the face runs lo -> hi
    bool operator<(const EdgeUse& o) const {
        return lo != o.lo ? lo < o.lo : (hi != o.hi ? hi < o.hi : face < o.face);
    }
};

bool isDegenerate(const Triangle& t) {
    return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
}

} // namespace

MeshTopology analyzeTopology(const TriangleMesh& mesh) {
    MeshTopology topo;
    const auto& tris = mesh.triangles;
    const std::size_t nf = tris.size(), nv = mesh.positions.size();

    std::vector<EdgeUse> uses;
    uses.reserve(3 * nf);
    for (FaceId f = 0; f < nf; ++f) {
        if (isDegenerate(tris[f])) continue;
        for (int k = 0; k < 3; ++k) {
            VertexId a = tris[f][k], b = tris[f][(k + 1) % 3];
            uses.push_back({std::min(a, b), std::max(a, b), f, a < b});
        }
    }
    std::sort(uses.begin(), uses.end());

    // Faces are joined through manifold edges only; orientation parity is propagated along
    // them to find non-orientable components (a face's parity says whether it must be
    // flipped to agree with its component's first face).
    UnionFind faceSets(nf);
    struct Link {
        FaceId a, b;
        VertexId lo, hi;
        bool sameDirection;
    };
    struct EdgeRecord {
        VertexId lo, hi;
        FaceId face;
    };
    using BoundaryEdge = EdgeRecord;
    std::vector<Link> links;
    std::vector<BoundaryEdge> boundaryEdges;
    std::vector<EdgeRecord> edgeRecords; // one per undirected edge, with one of its faces
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
        std::size_t k = j - i;
        edgeRecords.push_back({uses[i].lo, uses[i].hi, uses[i].face});
        if (k == 1)
            boundaryEdges.push_back({uses[i].lo, uses[i].hi, uses[i].face});
        else if (k == 2) {
            bool same = uses[i].forward == uses[i + 1].forward;
            if (same) ++topo.misorientedEdges;
            links.push_back({uses[i].face, uses[i + 1].face, uses[i].lo, uses[i].hi, same});
            faceSets.unite(uses[i].face, uses[i + 1].face);
        } else {
            ++topo.nonManifoldEdges;
            for (std::size_t m = i + 1; m < j; ++m) faceSets.unite(uses[i].face, uses[m].face);
        }
        i = j;
    }

    // Components, numbered by their lowest face.
    std::vector<std::uint32_t> componentOfFace(nf, kInvalidId);
    std::vector<std::uint32_t> componentOfRoot(nf, kInvalidId);
    for (FaceId f = 0; f < nf; ++f) {
        if (isDegenerate(tris[f])) continue;
        std::uint32_t r = faceSets.find(f);
        if (componentOfRoot[r] == kInvalidId) {
            componentOfRoot[r] = std::uint32_t(topo.components.size());
            topo.components.emplace_back();
        }
        componentOfFace[f] = componentOfRoot[r];
        topo.components[componentOfFace[f]].faces++;
    }

    // Orientability: two-colour the faces by parity along manifold edges.
    {
        std::vector<std::vector<std::pair<FaceId, bool>>> adjacency(nf);
        for (const Link& l : links) {
            adjacency[l.a].push_back({l.b, l.sameDirection});
            adjacency[l.b].push_back({l.a, l.sameDirection});
        }
        std::vector<signed char> parity(nf, -1);
        std::vector<FaceId> stack;
        for (FaceId seed = 0; seed < nf; ++seed) {
            if (parity[seed] >= 0 || componentOfFace[seed] == kInvalidId) continue;
            parity[seed] = 0;
            stack.push_back(seed);
            while (!stack.empty()) {
                FaceId f = stack.back();
                stack.pop_back();
                for (auto [g, same] : adjacency[f]) {
                    auto want = static_cast<signed char>(parity[f] ^ (same ? 1 : 0));
                    if (parity[g] < 0) {
                        parity[g] = want;
                        stack.push_back(g);
                    } else if (parity[g] != want) {
                        topo.components[componentOfFace[f]].orientable = false;
                    }
                }
            }
        }
    }

    // Vertices per component: (vertex, component) pairs, so a non-manifold vertex joining two
    // components counts in both, as each component's own Euler characteristic needs.
    {
        std::vector<std::pair<VertexId, std::uint32_t>> pairs;
        pairs.reserve(3 * nf);
        for (FaceId f = 0; f < nf; ++f)
            if (componentOfFace[f] != kInvalidId)
                for (VertexId v : tris[f]) pairs.push_back({v, componentOfFace[f]});
        std::sort(pairs.begin(), pairs.end());
        pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
        VertexId last = kInvalidId;
        for (auto [v, c] : pairs) {
            topo.components[c].vertices++;
            if (v != last) ++topo.referencedVertices;
            last = v;
        }
    }

    for (const EdgeRecord& e : edgeRecords) topo.components[componentOfFace[e.face]].edges++;

    // Boundary loops: connected pieces of the boundary-edge graph; a loop belongs to the
    // component of its first edge's face.
    {
        UnionFind vertexSets(nv);
        for (const BoundaryEdge& e : boundaryEdges) vertexSets.unite(e.lo, e.hi);
        std::vector<std::uint8_t> loopCounted(nv, 0);
        for (const BoundaryEdge& e : boundaryEdges) {
            std::uint32_t root = vertexSets.find(e.lo);
            if (loopCounted[root]) continue;
            loopCounted[root] = 1;
            topo.components[componentOfFace[e.face]].boundaryLoops++;
            topo.boundaryLoops++;
        }
    }

    // Fans: the corners at a vertex are joined through each edge with exactly two faces; a
    // vertex whose corners fall into more than one set has several fans. Linear, so a hostile
    // vertex of huge valence costs no more than its corners.
    {
        UnionFind corners(3 * nf);
        auto cornerOf = [&](FaceId f, VertexId v) {
            const Triangle& t = tris[f];
            return std::uint32_t(3 * f + (t[0] == v ? 0 : (t[1] == v ? 1 : 2)));
        };
        for (const Link& l : links) {
            corners.unite(cornerOf(l.a, l.lo), cornerOf(l.b, l.lo));
            corners.unite(cornerOf(l.a, l.hi), cornerOf(l.b, l.hi));
        }
        std::vector<std::uint32_t> firstRoot(nv, kInvalidId);
        std::vector<std::uint8_t> counted(nv, 0);
        for (FaceId f = 0; f < nf; ++f) {
            if (componentOfFace[f] == kInvalidId) continue;
            for (int k = 0; k < 3; ++k) {
                VertexId v = tris[f][k];
                std::uint32_t root = corners.find(3 * f + k);
                if (firstRoot[v] == kInvalidId)
                    firstRoot[v] = root;
                else if (firstRoot[v] != root && !counted[v]) {
                    counted[v] = 1;
                    ++topo.nonManifoldVertices;
                }
            }
        }
    }

    bool allGenus = !topo.components.empty();
    std::int64_t genusSum = 0;
    for (ComponentTopology& c : topo.components) {
        c.eulerCharacteristic = std::int64_t(c.vertices) - std::int64_t(c.edges) + std::int64_t(c.faces);
        std::int64_t twiceGenus = 2 - c.eulerCharacteristic - std::int64_t(c.boundaryLoops);
        topo.edges += c.edges;
        topo.faces += c.faces;
        topo.eulerCharacteristic += c.eulerCharacteristic;
        topo.orientable = topo.orientable && c.orientable;
        if (c.orientable && topo.nonManifoldEdges == 0 && twiceGenus >= 0 && twiceGenus % 2 == 0)
            c.genus = twiceGenus / 2;
        if (c.genus)
            genusSum += *c.genus;
        else
            allGenus = false;
    }
    if (!topo.manifold()) allGenus = false;
    if (allGenus) topo.genus = genusSum;
    return topo;
}

} // namespace mrmesh
