// The range-coded base complex of spec/FORMAT.md §15 (format/BaseComplexCoding.h): exact
// round trips up to the stated renumbering on every kind of topology, the code's size on
// shapes whose cost is known, and the decoder on strings no encoder wrote.
#include "format/Allocation.h"
#include "format/BaseComplexCoding.h"
#include "format/BaseEdges.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace mrmesh;
using namespace mrmesh::format;

namespace {

// Positions on a grid of `step`, vertices and faces shuffled and rotated so that nothing
// depends on the input already being in traversal order.
BaseComplexChunk quantized(const TriangleMesh& mesh, double step, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<std::uint32_t> vertexOrder(mesh.vertexCount()), faceOrder(mesh.faceCount());
    std::iota(vertexOrder.begin(), vertexOrder.end(), 0u);
    std::iota(faceOrder.begin(), faceOrder.end(), 0u);
    std::shuffle(vertexOrder.begin(), vertexOrder.end(), rng);
    std::shuffle(faceOrder.begin(), faceOrder.end(), rng);
    std::vector<std::uint32_t> newIndex(mesh.vertexCount());
    for (std::uint32_t i = 0; i < vertexOrder.size(); ++i) newIndex[vertexOrder[i]] = i;
    BaseComplexChunk base;
    for (std::uint32_t v : vertexOrder) {
        const Vec3& p = mesh.positions[v];
        base.positions.push_back({std::int32_t(std::lround(p.x / step)),
                                  std::int32_t(std::lround(p.y / step)),
                                  std::int32_t(std::lround(p.z / step))});
    }
    for (std::uint32_t t : faceOrder) {
        const auto& f = mesh.triangles[t];
        const int r = int(rng() % 3);
        base.faces.push_back({newIndex[f[r]], newIndex[f[(r + 1) % 3]], newIndex[f[(r + 2) % 3]]});
    }
    return base;
}

// Encodes, decodes, and checks the decoded complex against the input through the order.
std::size_t roundTrip(const BaseComplexChunk& base) {
    std::vector<std::uint8_t> bytes;
    BaseComplexOrder order;
    REQUIRE(encodeBaseComplex(base, bytes, order).ok());
    BaseComplexChunk decoded;
    const Status s = decodeBaseComplex(bytes.data(), bytes.size(), std::uint32_t(base.positions.size()),
                                       std::uint32_t(base.faces.size()), decoded);
    REQUIRE_MESSAGE(s.ok(), s.message);
    REQUIRE(decoded.faces.size() == base.faces.size());
    REQUIRE(decoded.positions.size() == base.positions.size());
    REQUIRE(order.inputVertex.size() == base.positions.size());
    REQUIRE(order.inputFace.size() == base.faces.size());
    std::vector<char> vertexSeen(base.positions.size(), 0), faceSeen(base.faces.size(), 0);
    for (std::size_t i = 0; i < decoded.positions.size(); ++i) {
        CHECK(decoded.positions[i] == base.positions[order.inputVertex[i]]);
        vertexSeen[order.inputVertex[i]] = 1;
    }
    for (std::size_t t = 0; t < decoded.faces.size(); ++t) {
        const auto& input = base.faces[order.inputFace[t]];
        faceSeen[order.inputFace[t]] = 1;
        for (int k = 0; k < 3; ++k)
            CHECK(order.inputVertex[decoded.faces[t][k]] == input[(k + order.rotation[t]) % 3]);
    }
    CHECK(std::count(vertexSeen.begin(), vertexSeen.end(), 1) == std::ptrdiff_t(vertexSeen.size()));
    CHECK(std::count(faceSeen.begin(), faceSeen.end(), 1) == std::ptrdiff_t(faceSeen.size()));
    return bytes.size();
}

Status decodeAs(const std::vector<std::uint8_t>& bytes, std::size_t m, std::size_t r) {
    BaseComplexChunk out;
    return decodeBaseComplex(bytes.data(), bytes.size(), std::uint32_t(m), std::uint32_t(r), out);
}

} // namespace

TEST_CASE("baseComplexCodingRoundTripsEveryTopology") {
    const TriangleMesh shapes[] = {
        test::tetrahedron(),
        test::cube(),
        test::torus(12, 8),
        test::disk(4, 12),
        test::grid(7, 5),
        test::icosphere(2),
        test::twoComponents(),
        test::pinchedTetrahedra(),
        test::cone(300, true),
        test::merged(test::torus(9, 6), test::translated(test::grid(3, 3), {3, 0, 0}))};
    for (std::uint32_t seed = 1; seed <= 3; ++seed)
        for (const TriangleMesh& mesh : shapes) roundTrip(quantized(mesh, 1e-3, seed));
}

TEST_CASE("baseComplexDecodedComplexIsInItsOwnCodedOrder") {
    // The traversal's numbering is canonical: a complex that came out of the decoder encodes
    // with no renumbering at all, which is what lets an encoder renumber once and be done.
    BaseComplexChunk base =
        quantized(test::merged(test::torus(8, 5), test::translated(test::disk(2, 7), {4, 0, 0})), 1e-3, 9);
    std::vector<std::uint8_t> bytes, again;
    BaseComplexOrder order, second;
    REQUIRE(encodeBaseComplex(base, bytes, order).ok());
    BaseComplexChunk decoded;
    REQUIRE(decodeBaseComplex(bytes.data(), bytes.size(), std::uint32_t(base.positions.size()),
                              std::uint32_t(base.faces.size()), decoded)
                .ok());
    REQUIRE(encodeBaseComplex(decoded, again, second).ok());
    for (std::size_t i = 0; i < second.inputVertex.size(); ++i) CHECK(second.inputVertex[i] == i);
    for (std::size_t t = 0; t < second.inputFace.size(); ++t) {
        CHECK(second.inputFace[t] == t);
        CHECK(second.rotation[t] == 0);
    }
    CHECK(again == bytes);
}

TEST_CASE("baseComplexCodingCodesConnectivityInAFewBitsPerFace") {
    // With every position the same, the residuals are all zero and cost almost nothing, so the
    // size is the connectivity's: a traversal code of a closed genus-0 mesh needs about two
    // bits per face (Edgebreaker's bound is 1.8 for any sphere-like mesh).
    BaseComplexChunk sphere = quantized(test::icosphere(4), 1e-3, 5);
    for (auto& p : sphere.positions) p = {0, 0, 0};
    const std::size_t bytes = roundTrip(sphere);
    MESSAGE(sphere.faces.size() << " faces in " << bytes << " bytes");
    CHECK(double(bytes) * 8 <= 2.5 * double(sphere.faces.size()));
}

TEST_CASE("baseComplexCodingPredictsSmoothPositions") {
    // Each coordinate of a unit sphere at a step of 1e-4 spans 2e4 steps, 15 bits: the
    // parallelogram rule must code well below that, and better the finer the sphere, since its
    // residual is the surface's curvature times the squared edge length.
    double bitsPerVertex[2];
    for (int level : {3, 4}) {
        const BaseComplexChunk sphere = quantized(test::icosphere(level), 1e-4, 6);
        const std::size_t bytes = roundTrip(sphere);
        bitsPerVertex[level - 3] = 8.0 * double(bytes) / double(sphere.positions.size());
        MESSAGE(sphere.positions.size() << " vertices in " << bytes << " bytes");
    }
    CHECK(bitsPerVertex[0] <= 0.7 * 45);
    CHECK(bitsPerVertex[1] <= bitsPerVertex[0] - 3);
}

TEST_CASE("baseComplexEncoderRejectsWhatIsNotABaseComplex") {
    BaseComplexChunk fin = quantized(test::tetrahedron(), 1e-3, 1);
    fin.faces.push_back({fin.faces[0][1], fin.faces[0][0], 3}); // a third face on an edge
    std::vector<std::uint8_t> bytes;
    BaseComplexOrder order;
    CHECK(encodeBaseComplex(fin, bytes, order).code == StatusCode::Invalid);
    BaseComplexChunk unused = quantized(test::tetrahedron(), 1e-3, 1);
    unused.positions.push_back({0, 0, 0});
    CHECK(encodeBaseComplex(unused, bytes, order).code == StatusCode::Invalid);
}

TEST_CASE("baseComplexDecoderRejectsWrongCountsAndTrailingBytes") {
    const BaseComplexChunk base = quantized(test::torus(10, 7), 1e-3, 2);
    std::vector<std::uint8_t> bytes;
    BaseComplexOrder order;
    REQUIRE(encodeBaseComplex(base, bytes, order).ok());
    const std::size_t m = base.positions.size(), r = base.faces.size();
    REQUIRE(decodeAs(bytes, m, r).ok());
    CHECK(decodeAs(bytes, m + 1, r).code == StatusCode::Invalid);
    CHECK(decodeAs(bytes, m - 1, r).code == StatusCode::Invalid);
    CHECK(decodeAs(bytes, m, r + 1).code == StatusCode::Invalid);
    // (A face count one too low may decode: an arithmetic code does not delimit itself, which is
    // why the counts come from the header, under its CRC.)
    std::vector<std::uint8_t> longer = bytes;
    longer.insert(longer.end(), 8, 0x5A);
    CHECK(decodeAs(longer, m, r).code == StatusCode::Invalid);
    std::vector<std::uint8_t> shorter(bytes.begin(), bytes.begin() + std::ptrdiff_t(bytes.size() / 2));
    CHECK(decodeAs(shorter, m, r).code == StatusCode::Invalid);
    CHECK(decodeAs({0xFF, 0xFF, 0xFF, 0xFF}, m, r).code == StatusCode::Invalid);
    CHECK(decodeAs(bytes, 2, r).code == StatusCode::Invalid);
    CHECK(decodeAs(bytes, m, 0).code == StatusCode::Invalid);
}

TEST_CASE("baseComplexDecoderOnHostileBytesGivesAValidComplexOrAnError") {
    // Whatever the bytes, the result is an error or a complex that passes the K0 rules: the
    // decoder never returns something the rest of the decoder core could trip over.
    std::mt19937 rng(17);
    int decoded = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<std::uint8_t> bytes(std::size_t(rng() % 48));
        for (auto& b : bytes) b = std::uint8_t(rng() % 4 == 0 ? 0 : rng());
        const std::uint32_t m = 3 + rng() % 6, r = 1 + rng() % 8;
        BaseComplexChunk out;
        const Status s = decodeBaseComplex(bytes.data(), bytes.size(), m, r, out);
        if (!s.ok()) {
            CHECK(s.code == StatusCode::Invalid);
            continue;
        }
        ++decoded;
        EdgeTable edges;
        CHECK(buildBaseEdges(out.faces, m, edges).ok());
    }
    MESSAGE(decoded << " of 2000 random strings decoded to a valid complex");
    // A claimed count far beyond what the bytes hold fails without first allocating for it:
    // under a 1 MiB limit (2^24 faces would need hundreds of MiB) the error is the stream's,
    // not the limit's.
    const std::vector<std::uint8_t> tiny = {0x12, 0x34};
    AllocationHook hook;
    hook.limit = 1u << 20;
    {
        AllocationScope scope(&hook);
        CHECK(decodeAs(tiny, kMaxBaseVertices, kMaxBaseFaces).code == StatusCode::Invalid);
    }
    CHECK(hook.refused == 0);
    CHECK(hook.peak < hook.limit);
}

TEST_CASE("baseComplexCodeMatchesTheSpecsTestVector") {
    // spec/FORMAT.md §17.2, vector 2: a tetrahedron, m = r = 4.
    const std::vector<std::uint8_t> expected = {0x8F, 0xF6, 0xE6, 0x43, 0x9D, 0xB1, 0xA4,
                                                0xD8, 0x5C, 0xC0, 0x60, 0x80, 0x49};
    BaseComplexChunk base;
    base.faces = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
    base.positions = {{0, 0, 0}, {100, 0, 0}, {0, 100, 0}, {0, 0, 100}};
    std::vector<std::uint8_t> bytes;
    BaseComplexOrder order;
    REQUIRE(encodeBaseComplex(base, bytes, order).ok());
    CHECK(bytes == expected);
    BaseComplexChunk decoded;
    REQUIRE(decodeBaseComplex(expected.data(), expected.size(), 4, 4, decoded).ok());
    const std::vector<std::array<std::uint32_t, 3>> faces = {{0, 1, 2}, {1, 0, 3}, {2, 1, 3}, {0, 2, 3}};
    CHECK(std::equal(decoded.faces.begin(), decoded.faces.end(), faces.begin(), faces.end()));
    CHECK(std::equal(decoded.positions.begin(), decoded.positions.end(), base.positions.begin(),
                     base.positions.end()));
}
