#include "codec/encode/remesh/maps/BoundaryChords.h"
#include "codec/encode/remesh/maps/HarmonicMap.h"
#include "codec/encode/remesh/maps/PolygonBoundary.h"
#include "codec/encode/remesh/paths/PlanarLocator.h"
#include "codec/encode/remesh/paths/SegmentTracer.h"
#include "support/PatchShapes.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

using namespace mrmesh;

namespace {

struct MappedPatch {
    DiskPatch patch;
    BoundaryCondition boundary;
    std::vector<Vec2> uv;
};

// The bumpy surface mapped onto a circle quadrilateral.
MappedPatch mappedBumpyPatch() {
    MappedPatch m;
    m.patch = diskPatchFromMesh(test::bumpySurface(20, 17));
    splitBoundaryChords(m.patch);
    const std::size_t nb = m.patch.boundary.size();
    std::vector<VertexId> corners;
    for (double f : {0.0, 0.2, 0.55, 0.8}) corners.push_back(m.patch.boundary[std::size_t(f * double(nb))]);
    m.boundary = circleBoundary(m.patch, corners);
    HarmonicMapResult r = computeHarmonicMap(m.patch, m.boundary);
    REQUIRE(r.embedding);
    m.uv = std::move(r.uv);
    return m;
}

// The identity map of the planar unit square grid, so that coordinates are exact.
MappedPatch identityGrid(int n) {
    MappedPatch m;
    m.patch = diskPatchFromMesh(test::grid(n, n));
    for (const Vec3& p : m.patch.positions) m.uv.push_back({p.x, p.y});
    return m;
}

Vec2 interpolate(const std::vector<Vec2>& uv, const Triangle& t, const std::array<double, 3>& b) {
    return uv[t[0]] * b[0] + uv[t[1]] * b[1] + uv[t[2]] * b[2];
}

// A random point of the convex polygon: a random point of a random fan triangle.
Vec2 randomPointIn(const std::vector<Vec2>& poly, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    std::uniform_int_distribution<std::size_t> pick(1, poly.size() - 2);
    const std::size_t i = pick(rng);
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    return poly[0] + (poly[i] - poly[0]) * a + (poly[i + 1] - poly[0]) * b;
}

bool contains(const Triangle& t, VertexId v) {
    return t[0] == v || t[1] == v || t[2] == v;
}

void checkBarycentric(const PlanarLocation& loc) {
    double sum = 0;
    for (double l : loc.barycentric) {
        CHECK(l >= 0);
        CHECK(l <= 1);
        sum += l;
    }
    CHECK(sum == doctest::Approx(1.0).epsilon(1e-14));
}

} // namespace

TEST_CASE("locatedInteriorPointsAreReproducedByTheirBarycentrics") {
    const MappedPatch m = mappedBumpyPatch();
    const PlanarLocator locator(m.uv, m.patch.triangles);
    std::mt19937 rng(4);
    const std::vector<Vec2> poly = m.boundary.polygon();
    for (int i = 0; i < 2000; ++i) {
        const Vec2 p = randomPointIn(poly, rng);
        const auto loc = locator.locate(p);
        REQUIRE(loc.has_value());
        checkBarycentric(*loc);
        CHECK(distance(interpolate(m.uv, m.patch.triangles[loc->face], loc->barycentric), p) <= 1e-12);
    }
}

TEST_CASE("pointsOutsideThePolygonAreNotLocated") {
    const MappedPatch m = mappedBumpyPatch();
    const PlanarLocator locator(m.uv, m.patch.triangles);
    Vec2 centre;
    for (const Vec2& c : m.boundary.polygon()) centre += c / double(m.boundary.sideCount());
    // Pushing boundary points away from an interior point leaves a convex polygon.
    for (const Vec2& b : m.boundary.positions) {
        CHECK_FALSE(locator.locate(centre + (b - centre) * 1.01).has_value());
        CHECK_FALSE(locator.locate(centre + (b - centre) * 5.0).has_value());
    }
    CHECK_FALSE(locator.locate({100, -100}).has_value());
    CHECK_FALSE(locator.locate({NAN, 0}).has_value());
}

TEST_CASE("verticesAndEdgePointsAreLocatedOnFacesHoldingThem") {
    const MappedPatch m = mappedBumpyPatch();
    const PlanarLocator locator(m.uv, m.patch.triangles);
    const double scale = 2.0; // the polygon is inscribed in the unit circle
    for (VertexId v = 0; v < m.uv.size(); ++v) {
        const auto loc = locator.locate(m.uv[v]);
        REQUIRE(loc.has_value());
        const Triangle& t = m.patch.triangles[loc->face];
        REQUIRE(contains(t, v));
        checkBarycentric(*loc);
        for (int k = 0; k < 3; ++k)
            if (t[k] == v) CHECK(loc->barycentric[k] == doctest::Approx(1.0).epsilon(1e-9));
        CHECK(distance(mapToSurface(m.patch, *loc), m.patch.positions[v]) <= 1e-9 * scale);
    }
    for (const Triangle& t : m.patch.triangles)
        for (int k = 0; k < 3; ++k) {
            const VertexId a = t[k], b = t[(k + 1) % 3];
            const auto loc = locator.locate((m.uv[a] + m.uv[b]) * 0.5);
            REQUIRE(loc.has_value());
            const Triangle& f = m.patch.triangles[loc->face];
            CHECK(contains(f, a));
            CHECK(contains(f, b));
            CHECK(distance(mapToSurface(m.patch, *loc),
                           (m.patch.positions[a] + m.patch.positions[b]) * 0.5) <= 1e-9 * scale);
        }
}

TEST_CASE("tracedSegmentCrossesExactlyTheEdgesItsLineSeparatesInOrder") {
    const MappedPatch m = mappedBumpyPatch();
    const SegmentTracer tracer(m.patch, m.uv);
    const std::vector<Vec2> poly = m.boundary.polygon();
    std::mt19937 rng(8);

    // Undirected edges and the faces on them.
    std::map<std::pair<VertexId, VertexId>, std::vector<FaceId>> edgeFaces;
    for (FaceId f = 0; f < m.patch.faceCount(); ++f)
        for (int k = 0; k < 3; ++k)
            edgeFaces[std::minmax(m.patch.triangles[f][k], m.patch.triangles[f][(k + 1) % 3])].push_back(f);

    for (int i = 0; i < 300; ++i) {
        const Vec2 a = randomPointIn(poly, rng), b = randomPointIn(poly, rng);
        const TracedSegment path = tracer.trace(a, b);
        REQUIRE(path.complete);
        REQUIRE(path.start.has_value());
        REQUIRE(path.end.has_value());
        REQUIRE(!path.faces.empty());
        CHECK(path.faces.front() == path.start->face);
        CHECK(path.faces.back() == path.end->face);

        const Vec2 d = b - a;
        double last = 0;
        std::set<std::pair<VertexId, VertexId>> traced;
        for (std::size_t c = 0; c < path.crossings.size(); ++c) {
            const PathCrossing& x = path.crossings[c];
            REQUIRE(x.kind == PathCrossing::Kind::Edge); // random segments miss vertices
            CHECK(x.edgeParameter >= 0);
            CHECK(x.edgeParameter <= 1);
            CHECK(x.segmentParameter > last);
            CHECK(x.segmentParameter < 1);
            last = x.segmentParameter;
            // On the segment, at the stated parameters of both the segment and the edge.
            CHECK(distance(x.uv, a + d * x.segmentParameter) <= 1e-12);
            CHECK(distance(x.uv, m.uv[x.a] * (1 - x.edgeParameter) + m.uv[x.b] * x.edgeParameter) <= 1e-12);
            CHECK(distance(x.point, m.patch.positions[x.a] * (1 - x.edgeParameter) +
                                        m.patch.positions[x.b] * x.edgeParameter) <= 1e-12);
            // Between the faces passed before and after it.
            const auto& faces = edgeFaces.at(std::minmax(x.a, x.b));
            REQUIRE(faces.size() == 2);
            CHECK(std::count(faces.begin(), faces.end(), path.faces[c]) == 1);
            CHECK(std::count(faces.begin(), faces.end(), path.faces[c + 1]) == 1);
            traced.insert(std::minmax(x.a, x.b));
        }
        CHECK(path.faces.size() == path.crossings.size() + 1);

        // Brute force: edges whose endpoints lie on opposite sides of the line and that meet it
        // between the segment's ends.
        std::set<std::pair<VertexId, VertexId>> expected;
        for (const auto& [e, faces] : edgeFaces) {
            const double sa = cross(d, m.uv[e.first] - a), sb = cross(d, m.uv[e.second] - a);
            if (!((sa > 0 && sb < 0) || (sa < 0 && sb > 0))) continue;
            const Vec2 p = m.uv[e.first] + (m.uv[e.second] - m.uv[e.first]) * (sa / (sa - sb));
            const double t = dot(p - a, d) / dot(d, d);
            if (t > 0 && t < 1) expected.insert(e);
        }
        CHECK(traced == expected);
        CHECK(traced.size() == path.crossings.size());
    }
}

TEST_CASE("segmentThroughAVertexReportsOneVertexHit") {
    const MappedPatch m = identityGrid(4);
    const SegmentTracer tracer(m.patch, m.uv);
    // Direction (1, 2) is no edge direction of the grid; the segment meets vertex (0.5, 0.5).
    const TracedSegment path = tracer.trace({0.3, 0.1}, {0.7, 0.9});
    REQUIRE(path.complete);
    const VertexId centre = 2 * 5 + 2;
    std::size_t vertexHits = 0;
    for (const PathCrossing& x : path.crossings) {
        if (x.kind == PathCrossing::Kind::Vertex) {
            ++vertexHits;
            CHECK(x.a == centre);
            CHECK(x.segmentParameter == doctest::Approx(0.5));
            CHECK(x.point == m.patch.positions[centre]);
        } else {
            // No edge at the vertex is reported as crossed there.
            CHECK(x.a != centre);
            CHECK(x.b != centre);
            CHECK(distance(x.uv, Vec2{0.5, 0.5}) > 1e-3);
        }
    }
    CHECK(vertexHits == 1);
    for (std::size_t c = 1; c < path.crossings.size(); ++c)
        CHECK(path.crossings[c].segmentParameter > path.crossings[c - 1].segmentParameter);
}

TEST_CASE("segmentAlongMeshEdgesReportsTheVerticesOnIt") {
    const MappedPatch m = identityGrid(4);
    const SegmentTracer tracer(m.patch, m.uv);
    // The grid's diagonals run from (i, i) to (i+1, i+1): the whole segment is on edges.
    const TracedSegment path = tracer.trace({0, 0}, {1, 1});
    REQUIRE(path.complete);
    REQUIRE(path.crossings.size() == 5);
    for (int i = 0; i <= 4; ++i) {
        const PathCrossing& x = path.crossings[std::size_t(i)];
        CHECK(x.kind == PathCrossing::Kind::Vertex);
        CHECK(x.a == VertexId(i * 5 + i));
        CHECK(x.segmentParameter == doctest::Approx(i / 4.0));
    }
    CHECK(path.faces.empty());

    // Ending inside an edge reports that edge at the end.
    const TracedSegment half = tracer.trace({0.25, 0.25}, {0.4, 0.4});
    REQUIRE(half.complete);
    REQUIRE(half.crossings.size() == 2);
    CHECK(half.crossings[0].kind == PathCrossing::Kind::Vertex);
    CHECK(half.crossings[1].kind == PathCrossing::Kind::Edge);
    CHECK(half.crossings[1].segmentParameter == 1.0);
    CHECK(distance(half.crossings[1].uv, Vec2{0.4, 0.4}) <= 1e-12);
}

TEST_CASE("segmentLeavingTheTriangulationIsIncomplete") {
    const MappedPatch m = identityGrid(4);
    const SegmentTracer tracer(m.patch, m.uv);
    const TracedSegment out = tracer.trace({0.1, 0.3}, {1.5, 0.6});
    CHECK_FALSE(out.complete);
    CHECK_FALSE(out.end.has_value());
    REQUIRE(!out.crossings.empty());
    for (const PathCrossing& x : out.crossings) CHECK(x.segmentParameter < 1);
    CHECK(out.crossings.back().uv.x == doctest::Approx(1.0)); // the last crossing is on the boundary
    const TracedSegment outside = tracer.trace({-1, -1}, {0.5, 0.5});
    CHECK_FALSE(outside.complete);
    CHECK_FALSE(outside.start.has_value());
}

TEST_CASE("segmentStartingOnAnEdgeReportsThatEdgeFirst") {
    const MappedPatch m = identityGrid(4);
    const SegmentTracer tracer(m.patch, m.uv);
    // A boundary edge's midpoint, then an interior diagonal's midpoint.
    for (const Vec2& start : {Vec2{0.125, 0.0}, Vec2{0.375, 0.375}}) {
        const TracedSegment path = tracer.trace(start, {0.6, 0.9});
        REQUIRE(path.complete);
        REQUIRE(!path.crossings.empty());
        const PathCrossing& first = path.crossings.front();
        CHECK(first.kind == PathCrossing::Kind::Edge);
        CHECK(first.segmentParameter == 0.0);
        CHECK(first.edgeParameter == doctest::Approx(0.5));
        CHECK(distance(first.uv, start) <= 1e-12);
        for (std::size_t c = 1; c < path.crossings.size(); ++c)
            CHECK(path.crossings[c].segmentParameter > path.crossings[c - 1].segmentParameter);
    }
}
