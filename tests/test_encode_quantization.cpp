// The encoder's choice of quantization step (codec/encode/EncodeMesh.cpp): every candidate
// share of ε2 gives a file that meets the same bounds, and the one kept is the smallest.
#include "codec/decode/Decoder.h"
#include "codec/encode/EncodeMesh.h"
#include "format/MrmReader.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace mrmesh;

namespace {

EncodeOptions optionsFor(double epsilon1, double epsilon2, std::vector<double> shares) {
    EncodeOptions o;
    o.remesh.epsilon1 = epsilon1;
    o.compression.epsilon2 = epsilon2;
    o.quantizationShares = std::move(shares);
    return o;
}

} // namespace

TEST_CASE("encodeMeshKeepsTheSmallestFileOfItsQuantizationCandidates") {
    const TriangleMesh mesh = test::torus(48, 24);
    const std::vector<double> shares = {0.125, 0.25, 0.5, 1.0};
    std::size_t smallest = ~std::size_t(0);
    for (double share : shares) {
        const EncodeResult one = encodeMesh(mesh, optionsFor(0.01, 0.01, {share}));
        CAPTURE(share);
        CHECK(one.quantizationShare == share);
        CHECK(one.compression.quantizationError <= share * 0.01);
        CHECK(one.compression.error <= 0.01);
        smallest = std::min(smallest, one.bytes.size());
    }
    const EncodeResult chosen = encodeMesh(mesh, optionsFor(0.01, 0.01, shares));
    CHECK(chosen.bytes.size() == smallest);
    CHECK(std::find(shares.begin(), shares.end(), chosen.quantizationShare) != shares.end());
    CHECK(chosen.compression.error <= 0.01);
    // What is kept is what was written: the file reads back to the same step and coefficients.
    format::MrmFile back;
    REQUIRE(format::readMrm(chosen.bytes.data(), chosen.bytes.size(), back).ok());
    CHECK(back.header.baseStep == chosen.compression.step);
    CHECK(back.header.coefficientCount == chosen.compression.kept.size());
}

TEST_CASE("encodeMeshRefusesAnEmptyListOfQuantizationShares") {
    CHECK_THROWS(encodeMesh(test::icosphere(2), optionsFor(0.05, 0.05, {})));
}
