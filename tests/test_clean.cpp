#include "convert/MeshIO.h"
#include "mesh/Clean.h"
#include "mesh/Error.h"
#include "mesh/Topology.h"
#include "support/Shapes.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace mrmesh;

namespace {

// An independent statement of what a cleaned mesh must be, written without the library's
// helpers: indices in range, every vertex used, every undirected edge in at most two faces
// and run in opposite directions when in two, and the faces around every vertex one fan.
void checkManifoldOriented(const TriangleMesh& m) {
    std::map<std::pair<VertexId, VertexId>, std::vector<std::pair<FaceId, bool>>> edges;
    std::vector<std::vector<FaceId>> facesAt(m.positions.size());
    for (FaceId f = 0; f < m.triangles.size(); ++f)
        for (int i = 0; i < 3; ++i) {
            VertexId a = m.triangles[f][i], b = m.triangles[f][(i + 1) % 3];
            REQUIRE(a < m.positions.size());
            REQUIRE(a != b);
            edges[std::minmax(a, b)].push_back({f, a < b});
            facesAt[a].push_back(f);
        }
    for (const auto& [edge, uses] : edges) {
        INFO("edge " << edge.first << "-" << edge.second);
        CHECK(uses.size() <= 2);
        if (uses.size() == 2) CHECK(uses[0].second != uses[1].second);
    }
    for (VertexId v = 0; v < m.positions.size(); ++v) {
        INFO("vertex " << v);
        const std::vector<FaceId>& around = facesAt[v];
        REQUIRE_FALSE(around.empty());
        // Flood the faces around v across edges (v, w) that have exactly two faces.
        std::set<FaceId> reached{around[0]};
        std::vector<FaceId> stack{around[0]};
        while (!stack.empty()) {
            FaceId f = stack.back();
            stack.pop_back();
            for (VertexId w : m.triangles[f]) {
                if (w == v) continue;
                const auto& uses = edges[std::minmax(v, w)];
                if (uses.size() != 2) continue;
                for (auto [g, dir] : uses)
                    if (reached.insert(g).second) stack.push_back(g);
            }
        }
        CHECK(reached.size() == around.size());
    }
}

struct Topology {
    std::size_t components = 0, boundaryEdges = 0, edges = 0;
    std::vector<std::size_t> facesPerComponent;
};

Topology topologyOf(const TriangleMesh& m) {
    std::map<std::pair<VertexId, VertexId>, std::vector<FaceId>> edges;
    for (FaceId f = 0; f < m.triangles.size(); ++f)
        for (int i = 0; i < 3; ++i)
            edges[std::minmax(m.triangles[f][i], m.triangles[f][(i + 1) % 3])].push_back(f);
    std::vector<FaceId> parent(m.triangles.size());
    std::iota(parent.begin(), parent.end(), 0u);
    auto root = [&](FaceId f) {
        while (parent[f] != f) f = parent[f];
        return f;
    };
    Topology t;
    for (const auto& [e, faces] : edges) {
        ++t.edges;
        if (faces.size() == 1) ++t.boundaryEdges;
        for (FaceId g : faces) parent[root(g)] = root(faces[0]);
    }
    std::map<FaceId, std::size_t> sizes;
    for (FaceId f = 0; f < m.triangles.size(); ++f) ++sizes[root(f)];
    t.components = sizes.size();
    for (auto [r, n] : sizes) t.facesPerComponent.push_back(n);
    return t;
}

double signedVolume(const TriangleMesh& m) {
    double v = 0;
    for (const Triangle& t : m.triangles)
        v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]])) / 6;
    return v;
}

// The bookkeeping promised in Clean.h.
void checkCountsAddUp(const TriangleMesh& in, const TriangleMesh& out, const CleanReport& r) {
    CHECK(out.vertexCount() ==
          in.vertexCount() - r.weldedExact - r.weldedTolerance - r.unreferencedVertices + r.addedVertices);
    CHECK(out.faceCount() == in.faceCount() - r.degenerateFaces - r.zeroAreaFaces - r.duplicateFaces);
}

TriangleMesh clean(const TriangleMesh& in, CleanReport& r, const CleanOptions& options = {}) {
    TriangleMesh out = cleanMesh(in, options, r);
    checkCountsAddUp(in, out, r);
    return out;
}

bool noRepairs(const CleanReport& r) {
    return r.weldedExact == 0 && r.weldedTolerance == 0 && r.unreferencedVertices == 0 &&
           r.degenerateFaces == 0 && r.zeroAreaFaces == 0 && r.duplicateFaces == 0 &&
           r.nonManifoldEdges == 0 && r.detachedFaces == 0 && r.addedEdges == 0 && r.isolatedFaces == 0 &&
           r.nonManifoldVertices == 0 && r.addedVertices == 0 && r.flippedFaces == 0 &&
           r.invertedComponents == 0 && r.orientable && r.refusal.empty();
}

// A repaired output is a fixed point. The copies made by the vertex split sit where their
// originals are, so a second pass welds them back and splits them again the same way.
void checkRepairedOutput(const TriangleMesh& out, const CleanReport& r) {
    CHECK(r.refusal.empty());
    checkManifoldOriented(out);
    CleanReport again;
    TriangleMesh twice = cleanMesh(out, {}, again);
    CHECK(again.weldedExact == again.addedVertices);
    CHECK(again.addedVertices == r.addedVertices);
    CHECK(again.degenerateFaces + again.zeroAreaFaces + again.duplicateFaces == 0);
    CHECK(again.flippedFaces + again.invertedComponents + again.unreferencedVertices == 0);
    CHECK(again.refusal.empty());
    CHECK(twice.positions == out.positions);
    CHECK(twice.triangles == out.triangles);
}

TriangleMesh soupOf(const TriangleMesh& m) {
    TriangleMesh s;
    for (const Triangle& t : m.triangles) {
        Triangle u;
        for (int i = 0; i < 3; ++i) {
            u[i] = VertexId(s.positions.size());
            s.positions.push_back(m.positions[t[i]]);
        }
        s.triangles.push_back(u);
    }
    return s;
}

TriangleMesh reversed(TriangleMesh m) {
    for (Triangle& t : m.triangles) std::swap(t[1], t[2]);
    return m;
}

// A strip of quads around a circle whose last quad joins the first with a half twist.
TriangleMesh moebiusStrip(int segments) {
    TriangleMesh m;
    for (int i = 0; i < segments; ++i) {
        const double u = 2 * std::numbers::pi * i / segments;
        const Vec3 centre{std::cos(u), std::sin(u), 0};
        const Vec3 across{std::cos(u / 2) * std::cos(u), std::cos(u / 2) * std::sin(u), std::sin(u / 2)};
        m.positions.push_back(centre - across * 0.3);
        m.positions.push_back(centre + across * 0.3);
    }
    for (int i = 0; i < segments; ++i) {
        VertexId b0 = VertexId(2 * i), t0 = b0 + 1;
        VertexId b1 = VertexId(2 * ((i + 1) % segments)), t1 = b1 + 1;
        if (i == segments - 1) std::swap(b1, t1); // the half twist
        m.triangles.push_back({b0, b1, t1});
        m.triangles.push_back({b0, t1, t0});
    }
    return m;
}

} // namespace

TEST_CASE("cleanLeavesWellFormedShapesUnchanged") {
    const std::vector<TriangleMesh> shapes = {test::tetrahedron(),  test::cube(),     test::torus(12, 8),
                                              test::disk(3, 10),    test::grid(4, 3), test::icosphere(2),
                                              test::twoComponents()};
    for (const TriangleMesh& shape : shapes) {
        CleanReport r;
        TriangleMesh out = clean(shape, r);
        CHECK(noRepairs(r));
        CHECK(out.positions == shape.positions);
        CHECK(out.triangles == shape.triangles);
        checkManifoldOriented(out);
    }
}

TEST_CASE("cleanWeldsCubeSoupIntoClosedCube") {
    const TriangleMesh soup = soupOf(test::cube());
    REQUIRE(soup.vertexCount() == 36);
    CleanReport r;
    TriangleMesh out = clean(soup, r);
    CHECK(r.weldedExact == 36 - 8);
    CHECK(out.vertexCount() == 8);
    CHECK(out.faceCount() == 12);
    Topology t = topologyOf(out);
    CHECK(t.components == 1);
    CHECK(t.boundaryEdges == 0);
    CHECK(signedVolume(out) > 0);
    checkRepairedOutput(out, r);
}

TEST_CASE("cleanWeldsNegativeZeroWithPositiveZero") {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-0.0, -0.0, 0.0}, {1, 1, -0.0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {3, 4, 5}};
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.weldedExact == 2);
    CHECK(out.vertexCount() == 4);
    CHECK(topologyOf(out).components == 1);
    checkRepairedOutput(out, r);
}

TEST_CASE("toleranceWeldMergesPairsWithinToleranceOnly") {
    const double tol = 1e-3;
    for (double factor : {0.9, 1.1}) {
        // Two triangles of a square whose shared diagonal is split by a small gap at one end.
        TriangleMesh m;
        m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, factor * tol}, {1, 1, 0}, {0, 1, 0}};
        m.triangles = {{0, 1, 2}, {3, 4, 5}};
        CleanOptions options;
        options.weldTolerance = tol;
        CleanReport r;
        TriangleMesh out = clean(m, r, options);
        INFO("distance = " << factor << " * tolerance");
        CHECK(r.weldedExact == 1);
        CHECK(r.weldedTolerance == (factor < 1 ? 1 : 0));
        CHECK(topologyOf(out).components == (factor < 1 ? 1u : 2u));
        // The representative keeps its own position.
        CHECK(out.positions[0] == Vec3{0, 0, 0});
        checkRepairedOutput(out, r);
    }
}

TEST_CASE("toleranceWeldDecidesTheBoundaryExactly") {
    // A pair a hair farther apart than the tolerance, although the rounded squared distance
    // says otherwise: the exact decision keeps them apart, and one ulp more tolerance joins them.
    const double tol = 0.7477175435459704;
    const Vec3 offset{0.3360923548096979, 0.6679247367517483, 0};
    REQUIRE(squaredNorm(offset) <= tol * tol); // what rounded arithmetic would conclude
    for (double t : {tol, std::nextafter(tol, 1.0)}) {
        TriangleMesh m;
        m.positions = {{0, 0, 0}, {5, 0, 0}, {5, 5, 0}, offset, {-5, 5, 0}, {-5, -5, 0}};
        m.triangles = {{0, 1, 2}, {3, 4, 5}};
        CleanOptions options;
        options.weldTolerance = t;
        CleanReport r;
        clean(m, r, options);
        CHECK(r.weldedTolerance == (t == tol ? 0 : 1));
    }
}

TEST_CASE("cleanDropsFacesWithRepeatedIndices") {
    TriangleMesh m = test::tetrahedron();
    m.positions.push_back(m.positions[1]); // an exact copy of vertex 1
    m.triangles.push_back({0, 0, 1});
    m.triangles.push_back({4, 1, 2}); // repeats vertex 1 once welded
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.weldedExact == 1);
    CHECK(r.degenerateFaces == 2);
    CHECK(out.triangles == test::tetrahedron().triangles);
    checkRepairedOutput(out, r);
}

TEST_CASE("cleanDropsExactlyCollinearFacesButKeepsSlivers") {
    TriangleMesh m = test::tetrahedron();
    m.positions.push_back({1, 0, 0}); // midpoint of the edge between vertices 0 and 1
    m.triangles.push_back({0, 4, 1});
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.zeroAreaFaces == 1);
    CHECK(r.unreferencedVertices == 1);
    CHECK(out.triangles == test::tetrahedron().triangles);
    checkRepairedOutput(out, r);

    TriangleMesh sliver;
    sliver.positions = {{0, 0, 0}, {2, 0, 0}, {1, 1e-300, 0}};
    sliver.triangles = {{0, 1, 2}};
    CleanReport rs;
    TriangleMesh kept = clean(sliver, rs);
    CHECK(rs.zeroAreaFaces == 0);
    CHECK(kept.faceCount() == 1);
}

TEST_CASE("cleanDropsDuplicateFacesOfEitherOrientation") {
    TriangleMesh m = test::cube();
    const Triangle a = m.triangles[0], b = m.triangles[5];
    m.triangles.push_back({a[1], a[2], a[0]}); // same face, rotated
    m.triangles.push_back({b[0], b[2], b[1]}); // same face, reversed
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.duplicateFaces == 2);
    CHECK(out.triangles == test::cube().triangles);
    checkRepairedOutput(out, r);
}

TEST_CASE("cleanReorientsTheFlippedMinorityOfATorus") {
    const TriangleMesh torus = test::torus(16, 12);
    std::vector<FaceId> order(torus.faceCount());
    std::iota(order.begin(), order.end(), 0u);
    std::mt19937 rng(12345);
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t flipped : {std::size_t(1), std::size_t(100), torus.faceCount() / 2 - 1}) {
        TriangleMesh m = torus;
        for (std::size_t k = 0; k < flipped; ++k)
            std::swap(m.triangles[order[k]][1], m.triangles[order[k]][2]);
        CleanReport r;
        TriangleMesh out = clean(m, r);
        INFO(flipped << " faces flipped");
        CHECK(r.flippedFaces == flipped);
        CHECK(r.invertedComponents == 0);
        CHECK(out.triangles == torus.triangles);
        checkRepairedOutput(out, r);
    }
}

TEST_CASE("cleanFlipsTheMinorityThenTurnsAClosedSurfaceOutward") {
    const TriangleMesh torus = test::torus(16, 12);
    TriangleMesh m = torus;
    const std::size_t flipped = torus.faceCount() - 84; // most faces inside out
    for (std::size_t f = 0; f < flipped; ++f) std::swap(m.triangles[f][1], m.triangles[f][2]);
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.flippedFaces == 84);
    CHECK(r.invertedComponents == 1);
    CHECK(out.triangles == torus.triangles);
}

TEST_CASE("cleanTurnsInsideOutIcosphereOutward") {
    const TriangleMesh inside = reversed(test::icosphere(2));
    REQUIRE(signedVolume(inside) < 0);
    CleanReport r;
    TriangleMesh out = clean(inside, r);
    CHECK(r.flippedFaces == 0);
    CHECK(r.invertedComponents == 1);
    CHECK(signedVolume(out) > 0);
    checkRepairedOutput(out, r);

    CleanOptions keep;
    keep.orientOutward = false;
    CleanReport rk;
    TriangleMesh left = clean(inside, rk, keep);
    CHECK(rk.invertedComponents == 0);
    CHECK(left.triangles == inside.triangles);
}

TEST_CASE("cleanSplitsPinchedVertexIntoTwoClosedTetrahedra") {
    const TriangleMesh m = test::pinchedTetrahedra();
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.nonManifoldVertices == 1);
    CHECK(r.addedVertices == 1);
    CHECK(r.nonManifoldEdges == 0);
    CHECK(out.vertexCount() == 8);
    Topology t = topologyOf(out);
    CHECK(t.components == 2);
    CHECK(t.boundaryEdges == 0);
    CHECK(t.facesPerComponent == std::vector<std::size_t>{4, 4});
    // Each closed tetrahedron: V - E + F = 2.
    CHECK(out.vertexCount() - t.edges + out.faceCount() == 2 * 2);
    checkRepairedOutput(out, r);
}

TEST_CASE("cleanCutsThirdPageOffABookOfTriangles") {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
    // Three separate pages: the first two pair up (the stored directions play no part, so
    // page 1, which runs the spine as page 0 does, is flipped) and page 2 is cut off.
    m.triangles = {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}};
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.nonManifoldEdges == 1);
    CHECK(r.detachedFaces == 1);
    CHECK(r.addedEdges == 0);
    CHECK(r.isolatedFaces == 0);
    CHECK(r.addedVertices == 2);
    CHECK(r.flippedFaces == 1);
    // The kept pair still shares the spine; the detached page shares no edge with it.
    CHECK(out.triangles[0][0] == out.triangles[1][0]);
    CHECK(out.triangles[0][1] == out.triangles[1][2]);
    Topology t = topologyOf(out);
    CHECK(t.components == 2);
    CHECK(t.facesPerComponent == std::vector<std::size_t>{2, 1});
    checkRepairedOutput(out, r);
}

TEST_CASE("cleanSplitsABookOfFourPagesIntoTwoEdgeCopiesKeepingEveryPage") {
    // Four separate pages on the spine 0-1: pages 0 and 1 pair up, then pages 2 and 3, each
    // pair on its own copy of the spine, whichever way the pages run it; one page of each pair
    // is flipped when they run it the same way.
    const std::vector<std::vector<Triangle>> layouts = {{{0, 1, 2}, {0, 1, 3}, {0, 1, 4}, {0, 1, 5}},
                                                        {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {1, 0, 5}},
                                                        {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}, {1, 0, 5}}};
    const std::uint64_t flips[] = {2, 0, 2};
    for (std::size_t k = 0; k < layouts.size(); ++k) {
        INFO("layout " << k);
        TriangleMesh m;
        m.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
        m.triangles = layouts[k];
        CleanReport r;
        TriangleMesh out = clean(m, r);
        CHECK(r.nonManifoldEdges == 1);
        CHECK(r.detachedFaces == 0);
        CHECK(r.addedEdges == 1);
        CHECK(r.isolatedFaces == 0);
        CHECK(r.addedVertices == 2); // the second copy of the spine's two endpoints
        CHECK(r.flippedFaces == flips[k]);
        auto spine = [&](FaceId f) {
            std::vector<VertexId> ends;
            for (VertexId v : out.triangles[f])
                if (out.positions[v].x == 0 && out.positions[v].y == 0) ends.push_back(v);
            std::sort(ends.begin(), ends.end());
            return ends;
        };
        CHECK(spine(0) == spine(1)); // each pair shares a copy of the spine
        CHECK(spine(2) == spine(3));
        CHECK(spine(0)[0] != spine(2)[0]); // and the two copies share no vertex
        CHECK(spine(0)[1] != spine(2)[1]);
        Topology t = topologyOf(out);
        CHECK(t.facesPerComponent == std::vector<std::size_t>{2, 2});
        CHECK(t.boundaryEdges == 8);
        checkRepairedOutput(out, r);
    }
}

TEST_CASE("cleanKeepsAClosedShellTogetherAndCutsTheFinOffItsEdge") {
    // A tetrahedron a b c e with a fin (b, a, d) on its edge ab. The fin comes before the
    // tetrahedron's second face on ab, but the two tetrahedron faces already belong to one
    // sheet, so they stay paired and the fin is the face cut from the edge.
    TriangleMesh m;
    const VertexId a = 0, b = 1, c = 2, d = 3, e = 4;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 1}, {0.5, 0.3, 1}};
    m.triangles = {{a, b, c}, {b, a, d}, {b, a, e}, {a, e, c}, {b, c, e}};
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.nonManifoldEdges == 1);
    CHECK(r.detachedFaces == 1);
    CHECK(r.isolatedFaces == 0);
    CHECK(r.addedVertices == 2);
    Topology t = topologyOf(out);
    CHECK(t.facesPerComponent == std::vector<std::size_t>{4, 1});
    CHECK(t.boundaryEdges == 3); // the closed tetrahedron has none
    checkRepairedOutput(out, r);
}

TEST_CASE("cleanIsolatesALeftoverFaceThatTheSplitCannotSeparate") {
    // Faces 1, 4 and 7 share edge 0-2 and all belong to one sheet. Faces 1 and 4 are the first
    // consistent pair; face 7 is joined to face 1 around vertex 0 (through face 3) and to face
    // 4 around vertex 2 (through face 5), so no split of 0 and 2 takes it off the pair's edge:
    // it is cut off all its edges.
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {3, 0, 0}, {1, 2, 0}, {1, 1, 2}, {2, -1, 1}, {-1, 1, 1}};
    m.triangles = {{3, 5, 1}, {2, 4, 0}, {2, 3, 4}, {1, 4, 0}, {5, 0, 2}, {1, 2, 5}, {5, 3, 4}, {0, 1, 2}};
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.zeroAreaFaces == 0);
    CHECK(r.nonManifoldEdges == 1);
    CHECK(r.detachedFaces == 1);
    CHECK(r.isolatedFaces == 1);
    CHECK(r.addedEdges == 0);
    // Face 7 alone, with three vertices of its own.
    for (VertexId v : out.triangles[7])
        for (FaceId f = 0; f < 7; ++f)
            CHECK(std::find(out.triangles[f].begin(), out.triangles[f].end(), v) == out.triangles[f].end());
    checkRepairedOutput(out, r);
}

TEST_CASE("cleanPairsAroundAnOddCycleThatTheEarliestPairsWouldClose") {
    // A Möbius band cut into halves A (quads 0-5) and B (quads 6-11, the twisted end) meeting
    // at two rungs, each rung also carrying a fin. B's faces from quad 9 on are stored
    // reversed, so at both rungs A's face and B's face run the rung in opposite directions:
    // pairing them at both (the earliest opposite pair) closes the band with its twist, an
    // odd cycle. A consistent choice exists: one rung pairs A with B, the other pairs one of
    // them with the fin, and the result is an orientable open band.
    TriangleMesh m = moebiusStrip(12);
    for (std::size_t f = 18; f < 24; ++f) std::swap(m.triangles[f][1], m.triangles[f][2]);
    const VertexId fin1 = VertexId(m.positions.size()), fin2 = fin1 + 1;
    m.positions.push_back({0, 0, 2});
    m.positions.push_back({0, 0, -2});
    m.triangles.push_back({12, 13, fin1}); // on the rung b6 t6 between A and B
    m.triangles.push_back({0, 1, fin2});   // on the rung b0 t0 where the twist joins them
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.nonManifoldEdges == 2);
    CHECK(r.detachedFaces == 2);
    CHECK(r.isolatedFaces == 0);
    CHECK(r.orientable);
    checkRepairedOutput(out, r);
}

TEST_CASE("cleanRefusesNonOrientableOnlyWhenASheetIsNonOrientableByItself") {
    // Random small soups in general position (no welds, no degenerate or duplicate faces):
    // the output is always manifold and oriented, except that a refusal for orientation
    // must be explained by a set of faces joined through exactly-two-face edges alone that
    // cannot be oriented, checked here by an independent flood.
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> coordinate(-1, 1);
    int refused = 0, repaired = 0;
    for (int iteration = 0; iteration < 3000; ++iteration) {
        TriangleMesh m;
        const int vertices = 5 + int(rng() % 4), faces = 4 + int(rng() % 10);
        for (int v = 0; v < vertices; ++v)
            m.positions.push_back({coordinate(rng), coordinate(rng), coordinate(rng)});
        std::set<std::array<VertexId, 3>> seen;
        for (int f = 0; f < faces; ++f) {
            Triangle t{VertexId(rng() % vertices), VertexId(rng() % vertices), VertexId(rng() % vertices)};
            std::array<VertexId, 3> key{t[0], t[1], t[2]};
            std::sort(key.begin(), key.end());
            if (key[0] == key[1] || key[1] == key[2] || !seen.insert(key).second) continue;
            m.triangles.push_back(t);
        }
        if (m.triangles.empty()) continue;
        CleanReport r;
        TriangleMesh out = clean(m, r);
        INFO("iteration " << iteration);
        REQUIRE(r.degenerateFaces + r.zeroAreaFaces + r.duplicateFaces + r.weldedExact == 0);
        if (r.orientable) {
            ++repaired;
            checkRepairedOutput(out, r);
            continue;
        }
        ++refused;
        std::map<std::pair<VertexId, VertexId>, std::vector<std::pair<FaceId, bool>>> uses;
        for (FaceId f = 0; f < m.triangles.size(); ++f)
            for (int i = 0; i < 3; ++i) {
                const VertexId a = m.triangles[f][i], b = m.triangles[f][(i + 1) % 3];
                uses[std::minmax(a, b)].push_back({f, a < b});
            }
        std::vector<int> flip(m.triangles.size(), -1);
        bool contradiction = false;
        for (FaceId seed = 0; seed < m.triangles.size(); ++seed) {
            if (flip[seed] >= 0) continue;
            flip[seed] = 0;
            std::vector<FaceId> stack{seed};
            while (!stack.empty()) {
                const FaceId f = stack.back();
                stack.pop_back();
                for (int i = 0; i < 3; ++i) {
                    const VertexId a = m.triangles[f][i], b = m.triangles[f][(i + 1) % 3];
                    const auto& u = uses[std::minmax(a, b)];
                    if (u.size() != 2) continue;
                    const auto [g, gForward] = u[0].first == f ? u[1] : u[0];
                    const int want = flip[f] ^ int(gForward == (a < b));
                    if (flip[g] < 0) {
                        flip[g] = want;
                        stack.push_back(g);
                    } else if (flip[g] != want) {
                        contradiction = true;
                    }
                }
            }
        }
        CHECK(contradiction);
    }
    CHECK(repaired > 0);
    CHECK(refused > 0);
}

TEST_CASE("cleanAcceptsTheDirtyBunnyAsAnOrientableManifold") {
    // trimesh's dirty bunny: 87 duplicate faces, 125 non-manifold edges and 9 edges whose two
    // faces run the same way, on a surface that can be oriented.
    const std::string path = test::requireSharedMesh("bunny_dirty_trimesh.ply");
    if (path.empty()) return;
    const TriangleMesh in = readMeshFile(path).mesh;
    CleanReport r;
    TriangleMesh out = clean(in, r);
    CHECK(r.refusal.empty());
    CHECK(r.orientable);
    CHECK(r.duplicateFaces == 87);
    CHECK(r.nonManifoldEdges == 125);
    CHECK(r.isolatedFaces == 0);
    // The bunny itself stays one piece; only stray faces hanging off it come loose.
    Topology t = topologyOf(out);
    CHECK(*std::max_element(t.facesPerComponent.begin(), t.facesPerComponent.end()) >
          out.faceCount() * 99 / 100);
    checkRepairedOutput(out, r);
}

TEST_CASE("cleanRefusesAMoebiusStripAsNonOrientable") {
    const TriangleMesh m = moebiusStrip(12);
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK_FALSE(r.orientable);
    CHECK(r.refusal.find("non-orientable") != std::string::npos);
    CHECK(r.flippedFaces == 0);
    CHECK(out.triangles == m.triangles); // left as it was
    // Still edge- and vertex-manifold: only the orientation is impossible.
    Topology t = topologyOf(out);
    CHECK(t.components == 1);
}

TEST_CASE("cleanRefusesNonManifoldInputWhenRepairIsOff") {
    CleanOptions noRepair;
    noRepair.repairNonManifold = false;

    TriangleMesh book;
    book.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
    book.triangles = {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}};
    CleanReport r;
    TriangleMesh out = clean(book, r, noRepair);
    CHECK(r.nonManifoldEdges == 1);
    CHECK(r.addedVertices == 0);
    CHECK(r.detachedFaces == 0);
    CHECK(r.refusal.find("non-manifold edge") != std::string::npos);
    CHECK(out.triangles == book.triangles);

    CleanReport rp;
    TriangleMesh pinched = clean(test::pinchedTetrahedra(), rp, noRepair);
    CHECK(rp.nonManifoldVertices == 1);
    CHECK(rp.refusal.find("non-manifold vertex 0 ") != std::string::npos);
    CHECK(pinched.vertexCount() == test::pinchedTetrahedra().vertexCount());
}

TEST_CASE("cleanThrowsOnNonFiniteReferencedVertexOnly") {
    TriangleMesh m = test::tetrahedron();
    m.positions.push_back({std::numeric_limits<double>::quiet_NaN(), 0, 0});
    CleanReport r;
    TriangleMesh out = clean(m, r); // unreferenced: simply dropped
    CHECK(r.unreferencedVertices == 1);
    CHECK(out.vertexCount() == 4);

    m.positions[2].y = std::numeric_limits<double>::infinity();
    try {
        cleanMesh(m, {}, r);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Mesh);
        CHECK(std::string(e.what()).find("vertex 2 ") != std::string::npos);
    }
}

TEST_CASE("cleanThrowsOnOutOfRangeIndex") {
    TriangleMesh m = test::tetrahedron();
    m.triangles.push_back({0, 1, 4});
    CleanReport r;
    try {
        cleanMesh(m, {}, r);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Mesh);
    }
}

TEST_CASE("cleanRefusesWhenNoFacesAreLeft") {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    m.triangles = {{0, 1, 2}, {0, 0, 1}};
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(out.faceCount() == 0);
    CHECK(out.vertexCount() == 0);
    CHECK(r.refusal == "no faces left after cleaning");
}

TEST_CASE("cleanIsDeterministic") {
    // Every kind of problem at once: a soup, duplicates, degenerate faces, a pinch, a book.
    TriangleMesh m =
        soupOf(test::merged(test::pinchedTetrahedra(), test::translated(test::torus(8, 6), {4, 0, 0})));
    m.triangles.push_back(m.triangles[3]);
    m.triangles.push_back({0, 0, 5});
    m.positions.push_back({4, 4, 4});
    m.positions.push_back({4, 4, 5});
    const VertexId p = VertexId(m.positions.size() - 2);
    m.triangles.push_back({m.triangles[7][0], m.triangles[7][1], p}); // a third page on an edge
    m.triangles.push_back({m.triangles[9][0], m.triangles[9][1], p + 1});
    std::mt19937 rng(7);
    for (Triangle& t : m.triangles)
        if (rng() % 5 == 0) std::swap(t[0], t[1]);
    CleanReport r1, r2;
    TriangleMesh a = clean(m, r1), b = clean(m, r2);
    CHECK(a.positions == b.positions);
    CHECK(a.triangles == b.triangles);
    CHECK(r1.refusal == r2.refusal);
    CHECK(r1.flippedFaces == r2.flippedFaces);
    CHECK(r1.addedVertices == r2.addedVertices);
    CHECK(r1.nonManifoldEdges >= 1);
    CHECK(r1.nonManifoldVertices >= 1);
    CHECK(r1.duplicateFaces == 1);
    CHECK(r1.degenerateFaces == 1);
    checkRepairedOutput(a, r1);
}

TEST_CASE("cleanWeldsALargeSoupIntoAClosedSphere") {
    const TriangleMesh sphere = test::icosphere(6);
    const TriangleMesh soup = soupOf(sphere);
    CleanReport r;
    TriangleMesh out = clean(soup, r);
    CHECK(out.vertexCount() == sphere.vertexCount());
    CHECK(r.weldedExact == soup.vertexCount() - sphere.vertexCount());
    CHECK(r.flippedFaces == 0);
    Topology t = topologyOf(out);
    CHECK(t.components == 1);
    CHECK(t.boundaryEdges == 0);
    CHECK(out.vertexCount() - t.edges + out.faceCount() == 2);
}

TEST_CASE("cleanDropsUnreferencedVerticesKeepingTheOrderOfTheRest") {
    const TriangleMesh tet = test::tetrahedron();
    TriangleMesh m;
    m.positions = {{9, 9, 9}, tet.positions[0], tet.positions[1],
                   {8, 8, 8}, tet.positions[2], tet.positions[3]};
    const VertexId at[4] = {1, 2, 4, 5};
    for (const Triangle& t : tet.triangles) m.triangles.push_back({at[t[0]], at[t[1]], at[t[2]]});
    CleanReport r;
    TriangleMesh out = clean(m, r);
    CHECK(r.unreferencedVertices == 2);
    CHECK(out.positions == tet.positions);
    CHECK(out.triangles == tet.triangles);
}

TEST_CASE("cleanPairsAHugeBookOfFacesOnOneEdgeInLinearTime") {
    // 20,000 pages on one spine: a hostile input that a quadratic pairing would not finish.
    TriangleMesh book;
    book.positions = {{0, 0, 0}, {0, 0, 1}};
    const int pages = 20000;
    for (int i = 0; i < pages; ++i) {
        double a = 2 * 3.141592653589793 * i / pages;
        book.positions.push_back({std::cos(a), std::sin(a), 0.5});
        book.triangles.push_back({0, 1, VertexId(2 + i)});
    }
    CleanReport report;
    TriangleMesh out = cleanMesh(book, CleanOptions{}, report);
    CHECK(report.refusal.empty());
    CHECK(report.nonManifoldEdges == 1);
    CHECK(out.triangles.size() == std::size_t(pages));
    MeshTopology topo = analyzeTopology(out);
    CHECK(topo.manifold());
}
