// LodDecoder on MrmFile structs built here (not read from bytes): checkpoint choice per mode,
// output equal to an independent synthesis, buffer sizes, and refusals.
#include "codec/decode/Decoder.h"
#include "support/MrmFixtures.h"
#include "support/Shapes.h"
#include "support/SubdividedParametrization.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <string>

using namespace mrmesh;
using namespace mrmesh::decode;
using format::StatusCode;

namespace {

TriangleMesh onSphere(TriangleMesh m) {
    for (Vec3& p : m.positions) p = p / norm(p);
    return m;
}

Vec3d dequantizeBase(const format::MrmFile& f, std::size_t i) {
    Vec3d p;
    for (int a = 0; a < 3; ++a)
        p[a] = f.header.origin[a] + f.header.baseStep * double(f.base.positions[i][a]);
    return p;
}

SubdivisionHierarchy hierarchyOf(const format::MrmFile& f, int levels) {
    std::vector<Face> faces(f.base.faces.begin(), f.base.faces.end());
    SubdivisionHierarchy h;
    REQUIRE(
        buildSubdivisionHierarchy(faces, std::uint32_t(f.base.positions.size()), levels, 1u << 30, h).ok());
    return h;
}

// Flags of the non-zero coefficients of segments 1..k, one vector per level below `depth`.
CoefficientFlags flagsUpTo(const format::MrmFile& f, const SubdivisionHierarchy& h, std::uint32_t k,
                           int depth) {
    CoefficientFlags nz(depth);
    for (int j = 0; j < depth; ++j) nz[j].assign(h.levels[j].edgeCount(), 0);
    for (std::uint32_t c = 0; c < k; ++c) {
        const format::Segment& s = f.segments[c];
        for (std::size_t i = 0; i < s.edges.size(); ++i)
            if (s.level < depth && s.values[i] != format::QuantizedVec{0, 0, 0}) nz[s.level][s.edges[i]] = 1;
    }
    return nz;
}

int deepestNonzero(const format::MrmFile& f, std::uint32_t k) {
    int d = -1;
    for (std::uint32_t c = 0; c < k; ++c)
        for (const format::QuantizedVec& q : f.segments[c].values)
            if (q != format::QuantizedVec{0, 0, 0}) d = std::max<int>(d, f.segments[c].level);
    return d;
}

// K^depth's positions for the coefficients of segments 1..k, written from §5, §7 and §10.
std::vector<Vec3d> referencePositions(const format::MrmFile& f, const SubdivisionHierarchy& h,
                                      std::uint32_t k, int depth) {
    std::vector<Vec3d> c(f.base.positions.size());
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = dequantizeBase(f, i);
    for (int j = 0; j < depth; ++j) {
        std::vector<Vec3d> w(h.levels[j].edgeCount(), Vec3d{0, 0, 0});
        for (std::uint32_t s = 0; s < k; ++s)
            if (f.segments[s].level == j)
                for (std::size_t i = 0; i < f.segments[s].edges.size(); ++i)
                    for (int a = 0; a < 3; ++a)
                        w[f.segments[s].edges[i]][a] =
                            f.header.levelStep[j] * double(f.segments[s].values[i][a]);
        synthesizeLevel(h, j, f.header.wavelet, w, c);
    }
    return c;
}

// A complete file: random sparse coefficients, `perLevel` segments per level (the last of
// each level may be empty), one explicit zero coefficient, CKPT faces and vertices from
// buildAdaptiveTriangulation, and error bounds that do not decrease monotonically.
format::MrmFile makeFile(const TriangleMesh& mesh, int J, format::Wavelet wavelet, double p,
                         std::uint32_t seed, int perLevel = 2) {
    format::MrmFile f = test::fileWithBase(mesh, J, wavelet);
    format::Header& hd = f.header;
    const SubdivisionHierarchy h = hierarchyOf(f, J);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pick(0, 1);
    std::uniform_int_distribution<int> value(-300, 300);
    for (int j = 0; j < J; ++j) {
        std::vector<std::uint32_t> edges;
        for (std::uint32_t e = 0; e < h.levels[j].edgeCount(); ++e)
            if (pick(rng) < p || (j == 0 && e == 0)) edges.push_back(e);
        for (int part = 0; part < perLevel; ++part) {
            format::Segment s;
            s.level = std::uint8_t(j);
            const std::size_t lo = edges.size() * part / perLevel, hi = edges.size() * (part + 1) / perLevel;
            for (std::size_t i = lo; i < hi; ++i) {
                s.edges.push_back(edges[i]);
                format::QuantizedVec q{value(rng), value(rng), value(rng)};
                if (q == format::QuantizedVec{0, 0, 0} || (j == 0 && edges[i] == 0)) q = {1, 0, 0};
                s.values.push_back(q);
            }
            f.segments.push_back(std::move(s));
        }
    }
    for (format::Segment& s : f.segments)
        if (!s.values.empty()) {
            s.values.front() = {0, 0, 0}; // allowed; counts as zero (§7)
            break;
        }
    hd.segmentCount = std::uint32_t(f.segments.size());

    std::uint64_t coefficients = 0;
    for (std::uint32_t k = 0; k <= hd.segmentCount; ++k) {
        format::Checkpoint c;
        if (k > 0) {
            coefficients += f.segments[k - 1].edges.size();
            c.level = f.segments[k - 1].level;
        }
        c.coefficients = coefficients;
        c.endOffset = 1000 + k;
        const AdaptiveTriangulation at =
            buildAdaptiveTriangulation(h, wavelet, flagsUpTo(f, h, k, deepestNonzero(f, k) + 1));
        c.faces = at.triangles.size();
        c.vertices = at.vertices.size();
        c.errorBound = 1.0 / double(1 + k) + (k % 3 == 2 ? 0.3 : 0.0); // bumps at k = 2, 5, ...
        f.checkpoints.push_back(c);
    }
    hd.coefficientCount = coefficients;
    f.reachedCheckpoint = hd.segmentCount;
    f.complete = true;
    return f;
}

format::MrmFile prefixOf(format::MrmFile f, std::uint32_t k) {
    f.segments.resize(k);
    f.reachedCheckpoint = k;
    f.complete = false;
    return f;
}

struct Output {
    std::vector<double> positions;
    std::vector<float> positionsF, normals;
    std::vector<std::uint32_t> indices;
};

// Buffers of exactly the reported sizes plus a guard, which must survive.
Output written(const LodDecoder& d) {
    const float guard = -12345.0f;
    Output o;
    o.positions.assign(3 * d.vertexCount() + 1, double(guard));
    o.positionsF.assign(3 * d.vertexCount() + 1, guard);
    o.normals.assign(3 * d.vertexCount() + 1, guard);
    o.indices.assign(3 * d.triangleCount() + 1, 0xDEADBEEFu);
    d.writePositions(o.positions.data());
    d.writePositions(o.positionsF.data());
    d.writeNormals(o.normals.data());
    d.writeIndices(o.indices.data());
    CHECK(o.positions.back() == double(guard));
    CHECK(o.positionsF.back() == guard);
    CHECK(o.normals.back() == guard);
    CHECK(o.indices.back() == 0xDEADBEEFu);
    o.positions.pop_back();
    o.positionsF.pop_back();
    o.normals.pop_back();
    o.indices.pop_back();
    return o;
}

// The decoder's adaptive output is the §11 triangulation of checkpoint k with ids compacted
// in increasing hierarchy order, positions bit-equal to the reference synthesis.
void checkAdaptiveOutput(const format::MrmFile& f, const LodDecoder& d, std::uint32_t k) {
    const int depth = deepestNonzero(f, k) + 1;
    CHECK(d.checkpoint() == k);
    CHECK(d.level() == depth);
    CHECK(d.errorBound() == f.checkpoints[k].errorBound);
    CHECK(d.triangleCount() == f.checkpoints[k].faces);
    CHECK(d.vertexCount() == f.checkpoints[k].vertices);
    const SubdivisionHierarchy h = hierarchyOf(f, depth);
    const AdaptiveTriangulation at =
        buildAdaptiveTriangulation(h, f.header.wavelet, flagsUpTo(f, h, k, depth));
    const std::vector<Vec3d> c = referencePositions(f, h, k, depth);
    const Output o = written(d);
    REQUIRE(o.positions.size() == 3 * at.vertices.size());
    bool same = true;
    for (std::size_t i = 0; i < at.vertices.size(); ++i)
        for (int a = 0; a < 3; ++a) same = same && o.positions[3 * i + a] == c[at.vertices[i]][a];
    CHECK(same);
    REQUIRE(o.indices.size() == 3 * at.triangles.size());
    bool sameFaces = true;
    for (std::size_t t = 0; t < at.triangles.size(); ++t)
        for (int a = 0; a < 3; ++a)
            sameFaces = sameFaces && at.vertices[o.indices[3 * t + a]] == at.triangles[t][a];
    CHECK(sameFaces);
}

const format::Wavelet kWavelets[] = {format::Wavelet::Lazy, format::Wavelet::Lifted};

} // namespace

TEST_CASE("lodDecoderCompleteDecodesTheLastReachedCheckpoint") {
    for (format::Wavelet wavelet : kWavelets) {
        CAPTURE(int(wavelet));
        const format::MrmFile f = makeFile(onSphere(test::icosphere(0)), 4, wavelet, 0.05, 3);
        LodDecoder d;
        REQUIRE(d.prepare(f, {}).ok());
        checkAdaptiveOutput(f, d, f.header.segmentCount);
        for (std::uint32_t k : {0u, 1u, 4u, 5u}) {
            CAPTURE(k);
            const format::MrmFile prefix = prefixOf(f, k);
            REQUIRE(d.prepare(prefix, {}).ok());
            checkAdaptiveOutput(prefix, d, k);
        }
    }
}

TEST_CASE("lodDecoderLevelModeOutputsTheUniformSynthesis") {
    for (format::Wavelet wavelet : kWavelets) {
        CAPTURE(int(wavelet));
        const format::MrmFile f = makeFile(test::torus(8, 4), 3, wavelet, 0.1, 5);
        const SubdivisionHierarchy h = hierarchyOf(f, 3);
        for (int L = 0; L <= 3; ++L) {
            CAPTURE(L);
            LodDecoder d;
            LodRequest request;
            request.mode = LodMode::Level;
            request.level = L;
            REQUIRE(d.prepare(f, request).ok());
            const std::uint32_t k = L == 0 ? 0 : std::uint32_t(2 * L); // two segments per level
            CHECK(d.checkpoint() == k);
            CHECK(d.errorBound() == f.checkpoints[k].errorBound);
            CHECK(d.level() == L);
            const std::vector<Vec3d> c = referencePositions(f, h, k, L);
            const Output o = written(d);
            REQUIRE(o.positions.size() == 3 * c.size());
            bool same = true;
            for (std::size_t i = 0; i < c.size(); ++i)
                for (int a = 0; a < 3; ++a) same = same && o.positions[3 * i + a] == c[i][a];
            CHECK(same);
            REQUIRE(o.indices.size() == 3 * h.levels[L].faces.size());
            bool sameFaces = true;
            for (std::size_t t = 0; t < h.levels[L].faces.size(); ++t)
                for (int a = 0; a < 3; ++a)
                    sameFaces = sameFaces && o.indices[3 * t + a] == h.levels[L].faces[t][a];
            CHECK(sameFaces);
            // Level mode ignores the adaptive option: it is the uniform mesh by definition.
            DecodeOptions uniformOnly;
            uniformOnly.adaptive = false;
            LodDecoder e;
            REQUIRE(e.prepare(f, request, uniformOnly).ok());
            CHECK(e.triangleCount() == d.triangleCount());
        }
    }
}

TEST_CASE("lodDecoderToleranceModeTakesTheFirstCheckpointMeetingTheBound") {
    const format::MrmFile f = makeFile(onSphere(test::octahedron()), 3, format::Wavelet::Lifted, 0.1, 8);
    // Bounds: 1, 1/2, 1/3 + 0.3, 1/4, 1/5, 1/6 + 0.3, 1/7.
    auto pick = [&](double tolerance) {
        LodDecoder d;
        LodRequest request;
        request.mode = LodMode::Tolerance;
        request.tolerance = tolerance;
        REQUIRE(d.prepare(f, request).ok());
        checkAdaptiveOutput(f, d, d.checkpoint());
        return d.checkpoint();
    };
    CHECK(pick(1.0) == 0);
    CHECK(pick(0.6) == 1);
    CHECK(pick(0.5) == 1);
    CHECK(pick(0.3) == 3);
    CHECK(pick(0.2) == 4);
    CHECK(pick(1.0 / 7) == 6);

    LodDecoder d;
    LodRequest tight;
    tight.mode = LodMode::Tolerance;
    tight.tolerance = 0.1;
    const format::Status s = d.prepare(f, tight);
    CHECK(s.code == StatusCode::BadRequest);
    CHECK(s.message.find("0.142857") != std::string::npos); // names the best bound available
    // A prefix offers only what it reached.
    tight.tolerance = 0.2;
    CHECK(d.prepare(prefixOf(f, 3), tight).code == StatusCode::BadRequest);
    CHECK(d.prepare(prefixOf(f, 4), tight).ok());
}

TEST_CASE("lodDecoderFacesModeTakesTheLastCheckpointWithinTheBudget") {
    const format::MrmFile f = makeFile(test::disk(1, 6), 4, format::Wavelet::Lifted, 0.08, 13);
    const std::uint32_t S = f.header.segmentCount;
    for (std::uint32_t k = 1; k <= S; ++k) REQUIRE(f.checkpoints[k].faces >= f.checkpoints[k - 1].faces);
    for (std::uint32_t k = 0; k <= S; ++k) {
        CAPTURE(k);
        LodDecoder d;
        LodRequest request;
        request.mode = LodMode::Faces;
        request.faces = f.checkpoints[k].faces;
        REQUIRE(d.prepare(f, request).ok());
        std::uint32_t expected = k;
        while (expected < S && f.checkpoints[expected + 1].faces <= request.faces) ++expected;
        CHECK(d.checkpoint() == expected);
        CHECK(d.triangleCount() <= request.faces);
        checkAdaptiveOutput(f, d, expected);
    }
    LodDecoder d;
    LodRequest request;
    request.mode = LodMode::Faces;
    request.faces = f.checkpoints[0].faces - 1;
    CHECK(d.prepare(f, request).code == StatusCode::BadRequest);
    request.faces = ~0ull;
    REQUIRE(d.prepare(prefixOf(f, 3), request).ok());
    CHECK(d.checkpoint() == 3);
}

TEST_CASE("lodDecoderFacesModeBudgetsTheUniformOutputWhenNotAdaptive") {
    const format::MrmFile f = makeFile(test::tetrahedron(), 3, format::Wavelet::Lazy, 0.2, 2);
    DecodeOptions uniform;
    uniform.adaptive = false;
    LodDecoder d;
    LodRequest request;
    request.mode = LodMode::Faces;
    request.faces = 4 * 16; // K² of the tetrahedron: the level-1 checkpoints only
    REQUIRE(d.prepare(f, request, uniform).ok());
    CHECK(d.checkpoint() == 4);
    CHECK(d.level() == 2);
    CHECK(d.triangleCount() == 64);
}

TEST_CASE("lodDecoderUniformOptionOutputsTheDeepestLevelPresent") {
    const format::MrmFile f = makeFile(test::cube(), 3, format::Wavelet::Lifted, 0.1, 21);
    DecodeOptions uniform;
    uniform.adaptive = false;
    LodDecoder d;
    REQUIRE(d.prepare(f, {}, uniform).ok());
    CHECK(d.level() == 3);
    CHECK(d.triangleCount() == 12u << 6);
    const SubdivisionHierarchy h = hierarchyOf(f, 3);
    const std::vector<Vec3d> c = referencePositions(f, h, f.header.segmentCount, 3);
    const Output o = written(d);
    REQUIRE(o.positions.size() == 3 * c.size());
    bool same = true;
    for (std::size_t i = 0; i < c.size(); ++i)
        for (int a = 0; a < 3; ++a) same = same && o.positions[3 * i + a] == c[i][a];
    CHECK(same);
}

TEST_CASE("lodDecoderWritesUnitNormalsAndFloatPositions") {
    const format::MrmFile f = makeFile(onSphere(test::icosphere(1)), 3, format::Wavelet::Lifted, 0.05, 4);
    LodDecoder d;
    REQUIRE(d.prepare(f, {}).ok());
    const Output o = written(d);
    bool unit = true, outward = true, rounded = true;
    for (std::size_t i = 0; i < d.vertexCount(); ++i) {
        const float* n = &o.normals[3 * i];
        const double length = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
        unit = unit && std::abs(length - 1) < 1e-6;
        const double* p = &o.positions[3 * i];
        outward = outward && n[0] * p[0] + n[1] * p[1] + n[2] * p[2] > 0.5; // a bumpy unit sphere
        for (int a = 0; a < 3; ++a) rounded = rounded && o.positionsF[3 * i + a] == float(p[a]);
    }
    CHECK(unit);
    CHECK(outward);
    CHECK(rounded);
    bool inRange = true;
    for (std::uint32_t v : o.indices) inRange = inRange && v < d.vertexCount();
    CHECK(inRange);
}

TEST_CASE("lodDecoderRejectsOutputsBeyondTheFaceLimitBeforeAllocating") {
    // J = 15 on a tetrahedron with one coefficient at level 14: K^15 has 4·4^15 = 2^32 faces.
    // Building it would need tens of gigabytes; the refusal must come from the count alone,
    // at once (the message names the limit, not an allocation failure).
    format::MrmFile f = makeFile(test::tetrahedron(), 0, format::Wavelet::Lifted, 0, 1);
    f.header.levels = 15;
    f.header.levelStep.assign(15, 1e-3);
    f.segments.clear();
    f.checkpoints.resize(1);
    for (int j = 0; j < 15; ++j) {
        format::Segment s;
        s.level = std::uint8_t(j);
        if (j == 14) {
            s.edges = {0};
            s.values = {{1, 2, 3}};
        }
        f.segments.push_back(s);
        format::Checkpoint c = f.checkpoints.back();
        c.level = std::uint8_t(j);
        c.endOffset += 1;
        c.coefficients += s.edges.size();
        f.checkpoints.push_back(c);
    }
    f.header.segmentCount = 15;
    f.header.coefficientCount = 1;
    f.reachedCheckpoint = 15;
    const auto start = std::chrono::steady_clock::now();
    LodDecoder d;
    format::Status s = d.prepare(f, {});
    CHECK(s.code == StatusCode::LimitExceeded);
    CHECK(s.message.find("268435456") != std::string::npos);
    LodRequest level;
    level.mode = LodMode::Level;
    level.level = 15;
    CHECK(d.prepare(f, level).code == StatusCode::LimitExceeded);
    // Below the deep level the file decodes, up to the caller's limit.
    DecodeOptions small;
    small.maxFaces = 4u << 6;
    level.level = 3;
    CHECK(d.prepare(f, level, small).ok());
    CHECK(d.triangleCount() == 4u << 6);
    level.level = 4;
    CHECK(d.prepare(f, level, small).code == StatusCode::LimitExceeded);
    CHECK(d.vertexCount() == 0); // a failed prepare leaves nothing behind
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 1.0);
}

TEST_CASE("lodDecoderRejectsRequestsTheFileCannotServe") {
    const format::MrmFile f = makeFile(test::tetrahedron(), 2, format::Wavelet::Lazy, 0.2, 9);
    LodDecoder d;
    LodRequest r;
    r.mode = LodMode::Level;
    r.level = -1;
    CHECK(d.prepare(f, r).code == StatusCode::BadRequest);
    r.level = 3;
    CHECK(d.prepare(f, r).code == StatusCode::BadRequest);
    r.level = 2; // needs checkpoint 4; the prefix has only part of level 1
    CHECK(d.prepare(prefixOf(f, 3), r).code == StatusCode::BadRequest);
    CHECK(d.prepare(prefixOf(f, 4), r).ok());
    r = {};
    r.mode = LodMode::Tolerance;
    r.tolerance = std::nan("");
    CHECK(d.prepare(f, r).code == StatusCode::BadRequest);
    r.tolerance = -1;
    CHECK(d.prepare(f, r).code == StatusCode::BadRequest);
    r = {};
    r.mode = LodMode::Faces;
    r.faces = 0;
    CHECK(d.prepare(f, r).code == StatusCode::BadRequest);
}

TEST_CASE("lodDecoderRejectsStructsThatBreakTheFormat") {
    const format::MrmFile good = makeFile(test::tetrahedron(), 2, format::Wavelet::Lifted, 0.3, 17);
    LodDecoder d;
    REQUIRE(d.prepare(good, {}).ok());
    auto rejected = [&](format::MrmFile f) { return d.prepare(f, {}).code == StatusCode::Invalid; };
    {
        format::MrmFile f = good;
        f.checkpoints.back().faces += 1; // disagrees with the segments
        CHECK(rejected(f));
    }
    {
        format::MrmFile f = good;
        f.segments.back().edges.back() = 1u << 20; // no such edge
        f.segments.back().values.back() = {1, 1, 1};
        CHECK(rejected(f));
    }
    {
        format::MrmFile f = good;
        f.segments[1].values.pop_back(); // unpaired
        CHECK(rejected(f));
    }
    {
        format::MrmFile f = good; // an edge in both segments of level 0
        REQUIRE(!f.segments[0].edges.empty());
        f.segments[1].edges.insert(f.segments[1].edges.begin(), f.segments[0].edges.back());
        f.segments[1].values.insert(f.segments[1].values.begin(), {1, 1, 1});
        std::sort(f.segments[1].edges.begin(), f.segments[1].edges.end());
        CHECK(rejected(f));
    }
    {
        format::MrmFile f = good;
        f.segments[0].level = 1; // disagrees with CKPT
        CHECK(rejected(f));
    }
    {
        format::MrmFile f = good;
        f.header.levelStep[1] = 0;
        CHECK(rejected(f));
    }
    {
        format::MrmFile f = good;
        f.base.faces[0][0] = 99; // no such vertex
        CHECK(rejected(f));
    }
    {
        format::MrmFile f = good;
        f.reachedCheckpoint = f.header.segmentCount + 1;
        CHECK(rejected(f));
    }
    CHECK(d.vertexCount() == 0);
    CHECK(d.triangleCount() == 0);
}
