// codec/encode/compress/CodedBaseOrder.h: renumbering the remesh into the base complex code's
// order names the same surface, and leaves K⁰ in its own coded order.
#include "codec/encode/compress/CodedBaseOrder.h"
#include "format/BaseComplexCoding.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <random>
#include <vector>

using namespace mrmesh;

namespace {

using Triangle3 = std::array<decode::Vec3d, 3>;

// Oriented triangles of the finest level as position triples, each rotated to start at its
// smallest corner, sorted: equal lists are the same oriented surface whatever the numbering.
std::vector<Triangle3> orientedTriangles(const decode::SubdivisionHierarchy& h,
                                         const std::vector<decode::Vec3d>& positions) {
    std::vector<Triangle3> out;
    for (const decode::Face& f : h.levels.back().faces) {
        Triangle3 t{positions[f[0]], positions[f[1]], positions[f[2]]};
        const int first = int(std::min_element(t.begin(), t.end()) - t.begin());
        std::rotate(t.begin(), t.begin() + first, t.end());
        out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST_CASE("codedBaseOrderNamesTheSameSurface") {
    const TriangleMesh shapes[] = {test::torus(7, 5), test::twoComponents(), test::disk(2, 9),
                                   test::pinchedTetrahedra()};
    std::mt19937 rng(4);
    for (const TriangleMesh& mesh : shapes) {
        // The input's own order shuffled, so the code's order differs from it.
        std::vector<std::uint32_t> faceOrder(mesh.faceCount());
        std::iota(faceOrder.begin(), faceOrder.end(), 0u);
        std::shuffle(faceOrder.begin(), faceOrder.end(), rng);
        std::vector<decode::Face> faces;
        for (std::uint32_t t : faceOrder) {
            const auto& f = mesh.triangles[t];
            faces.push_back({f[1], f[2], f[0]});
        }
        decode::SubdivisionHierarchy h;
        REQUIRE(
            decode::buildSubdivisionHierarchy(faces, std::uint32_t(mesh.vertexCount()), 3, ~0ull, h).ok());
        // Distinct random positions per vertex: only a true isomorphism maps triangles to triangles.
        std::vector<decode::Vec3d> positions(h.vertexCount());
        std::uniform_real_distribution<double> u(-1, 1);
        for (auto& p : positions) p = {u(rng), u(rng), u(rng)};

        const RenumberedRemesh r = renumberToCodedBaseOrder(h, positions);
        REQUIRE(r.hierarchy.finestLevel() == 3);
        REQUIRE(r.positions.size() == positions.size());
        CHECK(orientedTriangles(r.hierarchy, r.positions) == orientedTriangles(h, positions));
        std::vector<decode::Vec3d> sortedOld = positions, sortedNew = r.positions;
        std::sort(sortedOld.begin(), sortedOld.end());
        std::sort(sortedNew.begin(), sortedNew.end());
        CHECK(sortedOld == sortedNew); // a permutation: every vertex once

        // K⁰ is now in its own coded order.
        format::BaseComplexChunk base;
        base.faces.assign(r.hierarchy.levels[0].faces.begin(), r.hierarchy.levels[0].faces.end());
        base.positions.assign(mesh.vertexCount(), format::QuantizedVec{0, 0, 0});
        std::vector<std::uint8_t> code;
        format::BaseComplexOrder order;
        REQUIRE(format::encodeBaseComplex(base, code, order).ok());
        for (std::size_t i = 0; i < order.inputVertex.size(); ++i) CHECK(order.inputVertex[i] == i);
        for (std::size_t t = 0; t < order.inputFace.size(); ++t) {
            CHECK(order.inputFace[t] == t);
            CHECK(order.rotation[t] == 0);
        }
    }
}
