// The reference adaptive triangulation (spec §11) against the uniform synthesis it must
// reproduce. Every check works in the integer lattice of each base face at level J (a vertex
// of K^J has coordinates (u, v) with corner 0 at (n, 0), corner 1 at (0, n), corner 2 at the
// origin, n = 2^J), so orientation, degeneracy and containment are exact.
#include "codec/decode/AdaptiveTriangulation.h"
#include "codec/decode/Synthesis.h"
#include "mesh/Topology.h"
#include "support/Shapes.h"
#include "support/SubdividedParametrization.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <unordered_map>

using namespace mrmesh;
using namespace mrmesh::decode;

namespace {

using Flags = CoefficientFlags;

// The decoder's arrays use its allocation hook; tests compare them with plain vectors.
template <class T> std::vector<T> plain(const format::Vector<T>& v) {
    return {v.begin(), v.end()};
}
using Coefficients = std::vector<std::vector<Vec3d>>;

struct BaseCase {
    std::string name;
    std::vector<Face> faces;
    std::vector<Vec3d> positions;
};

// The coarse cases of the remesher tests (closed genus 0, an open disk, a torus, two
// components) plus an open grid, whose corner vertices have a single face.
std::vector<BaseCase> baseCases() {
    std::vector<BaseCase> out;
    auto add = [&](const std::string& name, const TriangleMesh& m) {
        BaseCase b{name, {}, {}};
        for (const Triangle& t : m.triangles) b.faces.push_back({t[0], t[1], t[2]});
        for (const Vec3& p : m.positions) b.positions.push_back({p.x, p.y, p.z});
        out.push_back(std::move(b));
    };
    for (const test::CoarseCase& c : test::coarseCases()) {
        TriangleMesh m = c.base;
        if (c.shape)
            for (Vec3& p : m.positions) p = c.shape(p);
        add(c.name, m);
    }
    add("grid", test::grid(3, 2));
    return out;
}

SubdivisionHierarchy hierarchyOf(const BaseCase& b, int levels) {
    SubdivisionHierarchy h;
    format::Status s =
        buildSubdivisionHierarchy(b.faces, std::uint32_t(b.positions.size()), levels, 1u << 30, h);
    REQUIRE(s.ok());
    return h;
}

// Each edge of each level carries a coefficient with probability p, of size ~2^-j with every
// component bounded away from 0, so that no flagged coefficient can look linear.
Coefficients randomCoefficients(const SubdivisionHierarchy& h, int levels, double p, std::mt19937& rng) {
    std::uniform_real_distribution<double> pick(0, 1), size(0.25, 1);
    Coefficients w(levels);
    for (int j = 0; j < levels; ++j) {
        w[j].assign(h.levels[j].edgeCount(), Vec3d{0, 0, 0});
        for (Vec3d& x : w[j])
            if (pick(rng) < p)
                for (double& c : x) c = (pick(rng) < 0.5 ? -0.3 : 0.3) * size(rng) / double(1 << j);
    }
    return w;
}

Flags flagsOf(const Coefficients& w) {
    Flags f(w.size());
    for (std::size_t j = 0; j < w.size(); ++j)
        for (const Vec3d& x : w[j]) f[j].push_back(x[0] != 0 || x[1] != 0 || x[2] != 0);
    return f;
}

std::vector<Vec3d> synthesize(const SubdivisionHierarchy& h, format::Wavelet wavelet, const BaseCase& b,
                              const Coefficients& w) {
    std::vector<Vec3d> c = b.positions;
    for (int j = 0; j < int(w.size()); ++j) synthesizeLevel(h, j, wavelet, w[j], c);
    return c;
}

using Point = std::array<std::int64_t, 2>;

std::int64_t cross(const Point& a, const Point& b, const Point& c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Lattice coordinates of every face corner at every level, and per base face the lattice
// point of each vertex of K^J in it (and back).
struct Lattice {
    int J = 0;
    std::int64_t n = 1;
    std::vector<std::vector<std::array<Point, 3>>> corners;        // [level][face]
    std::vector<std::unordered_map<std::uint32_t, Point>> pointOf; // [base face]: id -> point
    std::vector<std::map<Point, std::uint32_t>> idAt;              // [base face]: point -> id
    std::vector<std::vector<std::uint32_t>> baseFacesOf;           // [vertex id]

    Lattice(const SubdivisionHierarchy& h, int levels) : J(levels), n(std::int64_t(1) << levels) {
        const std::size_t r = h.levels[0].faces.size();
        corners.resize(J + 1);
        corners[0].assign(r, {Point{n, 0}, Point{0, n}, Point{0, 0}});
        for (int j = 0; j < J; ++j) {
            corners[j + 1].resize(4 * corners[j].size());
            for (std::size_t t = 0; t < corners[j].size(); ++t) {
                const auto& c = corners[j][t];
                auto mid = [](const Point& a, const Point& b) {
                    return Point{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
                };
                const Point n0 = mid(c[0], c[1]), n1 = mid(c[1], c[2]), n2 = mid(c[2], c[0]);
                corners[j + 1][4 * t + 0] = {c[0], n0, n2};
                corners[j + 1][4 * t + 1] = {n0, c[1], n1};
                corners[j + 1][4 * t + 2] = {n2, n1, c[2]};
                corners[j + 1][4 * t + 3] = {n0, n1, n2};
            }
        }
        pointOf.resize(r);
        idAt.resize(r);
        baseFacesOf.resize(h.levels[J].vertexCount);
        const HierarchyLevel& fine = h.levels[J];
        for (std::uint32_t t = 0; t < fine.faces.size(); ++t) {
            const std::uint32_t base = ancestorFace(t, J, 0);
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t id = fine.faces[t][k];
                const Point& p = corners[J][t][k];
                auto [it, inserted] = pointOf[base].emplace(id, p);
                REQUIRE(it->second == p); // one point per vertex in each base face
                if (inserted) baseFacesOf[id].push_back(base);
                idAt[base][p] = id;
            }
        }
    }

    std::int64_t baseArea() const { return n * n; }

    // Lattice points of the closed triangle abc (counter-clockwise), with its area weights.
    template <class F> void forEachPointIn(const std::array<Point, 3>& p, F&& f) const {
        const std::int64_t area = cross(p[0], p[1], p[2]);
        std::int64_t lo[2], hi[2];
        for (int a = 0; a < 2; ++a) {
            lo[a] = std::min({p[0][a], p[1][a], p[2][a]});
            hi[a] = std::max({p[0][a], p[1][a], p[2][a]});
        }
        for (std::int64_t u = lo[0]; u <= hi[0]; ++u)
            for (std::int64_t v = lo[1]; v <= hi[1]; ++v) {
                const Point x{u, v};
                const std::int64_t l0 = cross(x, p[1], p[2]), l1 = cross(p[0], x, p[2]),
                                   l2 = cross(p[0], p[1], x);
                if (l0 >= 0 && l1 >= 0 && l2 >= 0)
                    f(x, std::array<double, 3>{double(l0) / double(area), double(l1) / double(area),
                                               double(l2) / double(area)});
            }
    }
};

Vec3d interpolate(const std::array<double, 3>& l, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    Vec3d x;
    for (int k = 0; k < 3; ++k) x[k] = l[0] * a[k] + l[1] * b[k] + l[2] * c[k];
    return x;
}

double distance(const Vec3d& a, const Vec3d& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}

double scaleOf(const std::vector<Vec3d>& c) {
    double s = 1;
    for (const Vec3d& p : c)
        for (double x : p) s = std::max(s, std::abs(x));
    return s;
}

// Every adaptive triangle lies in one base face, is non-degenerate and turns like it; the
// triangles tile each base face (areas add up, every lattice point covered); and the adaptive
// surface, interpolated linearly in each triangle, passes through every vertex of K^J at its
// uniformly synthesized position.
void checkSameSurface(const Lattice& lattice, const AdaptiveTriangulation& at, const std::vector<Vec3d>& c) {
    const double tolerance = 1e-12 * scaleOf(c);
    std::vector<std::int64_t> area(lattice.pointOf.size(), 0);
    std::vector<std::set<Point>> covered(lattice.pointOf.size());
    double worst = 0;
    for (const Face& t : at.triangles) {
        std::uint32_t home = kNone;
        for (std::uint32_t base : lattice.baseFacesOf[t[0]])
            if (lattice.pointOf[base].count(t[1]) && lattice.pointOf[base].count(t[2])) {
                std::array<Point, 3> p{lattice.pointOf[base].at(t[0]), lattice.pointOf[base].at(t[1]),
                                       lattice.pointOf[base].at(t[2])};
                if (cross(p[0], p[1], p[2]) != 0) {
                    REQUIRE(home == kNone);
                    home = base;
                }
            }
        REQUIRE_MESSAGE(home != kNone, "a triangle is degenerate or spans base faces");
        const auto& pts = lattice.pointOf[home];
        const std::array<Point, 3> p{pts.at(t[0]), pts.at(t[1]), pts.at(t[2])};
        const std::int64_t a = cross(p[0], p[1], p[2]);
        REQUIRE_MESSAGE(a > 0, "a triangle turns against its base face");
        area[home] += a;
        lattice.forEachPointIn(p, [&](const Point& x, const std::array<double, 3>& l) {
            const std::uint32_t id = lattice.idAt[home].at(x);
            worst = std::max(worst, distance(interpolate(l, c[t[0]], c[t[1]], c[t[2]]), c[id]));
            covered[home].insert(x);
        });
    }
    CHECK(worst <= tolerance);
    for (std::size_t base = 0; base < area.size(); ++base) {
        CHECK(area[base] == lattice.baseArea());
        CHECK(covered[base].size() == lattice.idAt[base].size());
    }
}

TriangleMesh compactMesh(const AdaptiveTriangulation& at) {
    TriangleMesh m;
    std::unordered_map<std::uint32_t, VertexId> index;
    for (std::uint32_t v : at.vertices) index.emplace(v, VertexId(index.size()));
    m.positions.resize(at.vertices.size());
    for (const Face& t : at.triangles)
        m.triangles.push_back({index.at(t[0]), index.at(t[1]), index.at(t[2])});
    return m;
}

TriangleMesh baseMesh(const BaseCase& b) {
    TriangleMesh m;
    m.positions.resize(b.positions.size());
    for (const Face& f : b.faces) m.triangles.push_back({f[0], f[1], f[2]});
    return m;
}

// Manifold, consistently oriented, watertight where K⁰ is, with K⁰'s topology.
void checkTopology(const BaseCase& b, const AdaptiveTriangulation& at) {
    std::set<std::uint32_t> named;
    for (const Face& t : at.triangles) named.insert(t.begin(), t.end());
    CHECK(std::is_sorted(at.vertices.begin(), at.vertices.end()));
    CHECK(std::vector<std::uint32_t>(named.begin(), named.end()) == plain(at.vertices));

    const MeshTopology t0 = analyzeTopology(baseMesh(b)), t = analyzeTopology(compactMesh(at));
    CHECK(t.manifold());
    CHECK(t.misorientedEdges == 0);
    CHECK(t.eulerCharacteristic == t0.eulerCharacteristic);
    CHECK(t.boundaryLoops == t0.boundaryLoops);
    CHECK(t.components.size() == t0.components.size());
    std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
    for (const Face& f : at.triangles)
        for (int k = 0; k < 3; ++k) CHECK(directed.insert({f[k], f[(k + 1) % 3]}).second);
    if (t0.boundaryLoops == 0)
        for (const auto& [a, c] : directed) CHECK(directed.count({c, a}) == 1);
}

// The §11 leaves found without the rule: for generic coefficients a face is split exactly when
// the synthesized function is not linear on it (each flagged coefficient makes it non-linear
// where the rule says, and nowhere else). Returns the leaf count, the leaf corners and the
// triangle count Σ (1 + hanging vertices).
struct ReferenceLeaves {
    std::uint64_t leaves = 0, triangles = 0;
    std::vector<std::uint32_t> vertices;
};

ReferenceLeaves referenceLeaves(const SubdivisionHierarchy& h, const Lattice& lattice,
                                const std::vector<Vec3d>& c) {
    const int J = lattice.J;
    const double tolerance = 1e-9 * scaleOf(c);
    std::vector<std::vector<std::uint8_t>> leaf(J + 1);
    std::vector<std::uint8_t> inTree(h.levels[0].faces.size(), 1), next;
    ReferenceLeaves out;
    std::set<std::uint32_t> corners;
    for (int j = 0; j <= J; ++j) {
        const HierarchyLevel& l = h.levels[j];
        leaf[j].assign(l.faces.size(), 0);
        next.assign(4 * l.faces.size(), 0);
        for (std::uint32_t t = 0; t < l.faces.size(); ++t) {
            if (!inTree[t]) continue;
            const std::uint32_t base = ancestorFace(t, j, 0);
            const Face& f = l.faces[t];
            bool linear = true;
            lattice.forEachPointIn(lattice.corners[j][t],
                                   [&](const Point& x, const std::array<double, 3>& w) {
                                       const Vec3d p = interpolate(w, c[f[0]], c[f[1]], c[f[2]]);
                                       if (distance(p, c[lattice.idAt[base].at(x)]) > tolerance)
                                           linear = false;
                                   });
            if (linear) {
                leaf[j][t] = 1;
                ++out.leaves;
                corners.insert(f.begin(), f.end());
            } else {
                REQUIRE(j < J);
                for (int k = 0; k < 4; ++k) next[4 * t + k] = 1;
            }
        }
        inTree.swap(next);
    }
    out.vertices.assign(corners.begin(), corners.end());
    // Hanging vertices: leaf corners strictly inside a leaf's sides.
    for (int j = 0; j <= J; ++j)
        for (std::uint32_t t = 0; t < leaf[j].size(); ++t) {
            if (!leaf[j][t]) continue;
            const std::uint32_t base = ancestorFace(t, j, 0);
            const auto& p = lattice.corners[j][t];
            std::uint64_t hanging = 0;
            for (int k = 0; k < 3; ++k) {
                const Point &a = p[k], &b = p[(k + 1) % 3];
                const std::int64_t steps = std::max(std::abs(b[0] - a[0]), std::abs(b[1] - a[1]));
                for (std::int64_t s = 1; s < steps; ++s) {
                    const Point x{a[0] + (b[0] - a[0]) / steps * s, a[1] + (b[1] - a[1]) / steps * s};
                    hanging += corners.count(lattice.idAt[base].at(x));
                }
            }
            out.triangles += 1 + hanging;
        }
    return out;
}

const format::Wavelet kWavelets[] = {format::Wavelet::Lazy, format::Wavelet::Lifted};
const char* nameOf(format::Wavelet w) {
    return w == format::Wavelet::Lazy ? "lazy" : "lifted";
}

} // namespace

TEST_CASE("adaptiveTriangulationRepresentsTheUniformSurfaceExactly") {
    const int J = 4;
    for (const BaseCase& b : baseCases()) {
        const SubdivisionHierarchy h = hierarchyOf(b, J);
        const Lattice lattice(h, J);
        for (format::Wavelet wavelet : kWavelets)
            for (double p : {0.01, 0.05, 0.3}) {
                CAPTURE(b.name);
                CAPTURE(nameOf(wavelet));
                CAPTURE(p);
                std::mt19937 rng(std::uint32_t(1000 * p) + 7 * std::uint32_t(wavelet));
                const Coefficients w = randomCoefficients(h, J, p, rng);
                const AdaptiveTriangulation at = buildAdaptiveTriangulation(h, wavelet, flagsOf(w));
                checkSameSurface(lattice, at, synthesize(h, wavelet, b, w));
                checkTopology(b, at);
            }
    }
}

TEST_CASE("adaptiveTriangulationSplitsExactlyWhereTheFunctionIsNotLinear") {
    const int J = 4;
    for (const BaseCase& b : baseCases()) {
        const SubdivisionHierarchy h = hierarchyOf(b, J);
        const Lattice lattice(h, J);
        for (format::Wavelet wavelet : kWavelets)
            for (double p : {0.02, 0.1}) {
                CAPTURE(b.name);
                CAPTURE(nameOf(wavelet));
                CAPTURE(p);
                std::mt19937 rng(std::uint32_t(977 * p) + 3 * std::uint32_t(wavelet));
                const Coefficients w = randomCoefficients(h, J, p, rng);
                const AdaptiveTriangulation at = buildAdaptiveTriangulation(h, wavelet, flagsOf(w));
                const ReferenceLeaves ref = referenceLeaves(h, lattice, synthesize(h, wavelet, b, w));
                CHECK(at.leaves == ref.leaves);
                CHECK(plain(at.vertices) == ref.vertices);
                CHECK(at.triangles.size() == ref.triangles); // leaves + hanging vertices
            }
    }
}

TEST_CASE("adaptiveTriangulationOfZeroCoefficientsIsTheBaseComplex") {
    const int J = 3;
    for (const BaseCase& b : baseCases()) {
        CAPTURE(b.name);
        const SubdivisionHierarchy h = hierarchyOf(b, J);
        std::vector<std::uint32_t> baseVertices(b.positions.size());
        for (std::uint32_t v = 0; v < baseVertices.size(); ++v) baseVertices[v] = v;
        for (format::Wavelet wavelet : kWavelets)
            for (int depth : {0, J}) {
                Flags zero(depth);
                for (int j = 0; j < depth; ++j) zero[j].assign(h.levels[j].edgeCount(), 0);
                const AdaptiveTriangulation at = buildAdaptiveTriangulation(h, wavelet, zero);
                CHECK(plain(at.triangles) == b.faces);
                CHECK(plain(at.vertices) == baseVertices);
                CHECK(at.leaves == b.faces.size());
            }
    }
}

TEST_CASE("adaptiveTriangulationOfAllNonzeroCoefficientsIsTheUniformMesh") {
    const int J = 3;
    for (const BaseCase& b : baseCases()) {
        CAPTURE(b.name);
        const SubdivisionHierarchy h = hierarchyOf(b, J);
        Flags all(J);
        for (int j = 0; j < J; ++j) all[j].assign(h.levels[j].edgeCount(), 1);
        auto canonical = [](std::vector<Face> faces) { // rotation-independent, for comparison
            for (Face& f : faces) std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
            std::sort(faces.begin(), faces.end());
            return faces;
        };
        for (format::Wavelet wavelet : kWavelets) {
            const AdaptiveTriangulation at = buildAdaptiveTriangulation(h, wavelet, all);
            CHECK(at.triangles.size() == b.faces.size() << (2 * J));
            CHECK(at.leaves == at.triangles.size());
            CHECK(at.vertices.size() == h.levels[J].vertexCount);
            CHECK(canonical(plain(at.triangles)) == canonical(h.levels[J].faces));
        }
    }
}

TEST_CASE("adaptiveTriangulationOfOneFineCoefficientSplitsOnlyAroundIt") {
    // One coefficient on an interior edge of the finest level of the octahedron: lazy splits
    // the two faces of K^{J-1} on that edge and their ancestors; lifted also every face whose
    // closure holds an endpoint. Either way the count is a small constant, not r·4^J.
    const int J = 5;
    const BaseCase b = baseCases().front();
    REQUIRE(b.name == "octahedron");
    const SubdivisionHierarchy h = hierarchyOf(b, J);
    const Lattice lattice(h, J);
    Coefficients w(J);
    for (int j = 0; j < J; ++j) w[j].assign(h.levels[j].edgeCount(), Vec3d{0, 0, 0});
    const std::uint32_t e = 2 * h.levels[J - 2].edgeCount() + 5; // inside a face of K^{J-2}
    w[J - 1][e] = {0.01, -0.02, 0.03};
    std::uint64_t faces[2];
    for (format::Wavelet wavelet : kWavelets) {
        CAPTURE(nameOf(wavelet));
        const AdaptiveTriangulation at = buildAdaptiveTriangulation(h, wavelet, flagsOf(w));
        checkSameSurface(lattice, at, synthesize(h, wavelet, b, w));
        checkTopology(b, at);
        faces[int(wavelet)] = at.triangles.size();
        CHECK(at.triangles.size() < 200);
    }
    CHECK(faces[0] < faces[1]);
}

TEST_CASE("adaptiveTriangulationOfSparseCoefficientsHasFarFewerFacesThanTheUniformMesh") {
    // Reported per non-zero coefficient: what a sparse file costs at decode time.
    const int J = 5;
    for (const BaseCase& b : baseCases()) {
        if (b.name != "icosahedron" && b.name != "torus" && b.name != "disk") continue;
        const SubdivisionHierarchy h = hierarchyOf(b, J);
        const std::uint64_t uniform = b.faces.size() << (2 * J);
        for (double p : {0.002, 0.01, 0.05}) {
            std::uint64_t faces[2] = {0, 0}, count = 0;
            for (format::Wavelet wavelet : kWavelets) {
                std::mt19937 rng(std::uint32_t(5000 * p)); // the same set for both wavelets
                const Coefficients w = randomCoefficients(h, J, p, rng);
                const Flags f = flagsOf(w);
                count = 0;
                for (const auto& level : f) count += std::count(level.begin(), level.end(), 1);
                faces[int(wavelet)] = buildAdaptiveTriangulation(h, wavelet, f).triangles.size();
            }
            MESSAGE(b.name << " J=5 p=" << p << ": " << count << " coefficients, K^J " << uniform
                           << " faces; lazy " << faces[0] << " (" << double(faces[0]) / double(count)
                           << "/coef), lifted " << faces[1] << " (" << double(faces[1]) / double(count)
                           << "/coef)");
            CHECK(faces[0] <= faces[1]); // lifted splits a superset of the faces
            if (p <= 0.01) CHECK(faces[1] < uniform / 4);
        }
    }
}

TEST_CASE("adaptiveTriangulationIsFastOnADeepHierarchy") {
    // 20·4^7 = 327,680 faces of K^J and a sparse set: linear-time passes only.
    const int J = 7;
    BaseCase b;
    for (const BaseCase& c : baseCases())
        if (c.name == "icosahedron") b = c;
    const SubdivisionHierarchy h = hierarchyOf(b, J);
    std::mt19937 rng(11);
    const Flags f = flagsOf(randomCoefficients(h, J, 0.01, rng));
    const auto start = std::chrono::steady_clock::now();
    const AdaptiveTriangulation at = buildAdaptiveTriangulation(h, format::Wavelet::Lifted, f);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    MESSAGE("J=7 icosahedron, lifted, p=0.01: " << at.triangles.size() << " faces in " << seconds << " s");
    CHECK(at.triangles.size() < b.faces.size() << (2 * J));
    CHECK(seconds < 2.0);
}
