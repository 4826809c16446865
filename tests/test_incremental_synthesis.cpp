// Moving between checkpoints by the coefficients that differ (IncrementalSynthesis) gives
// the mesh a fresh decode gives: the same triangles and, to float rounding, the same
// positions, on random walks over every checkpoint (adaptive and uniform, lifted and lazy);
// and a move by one fine segment changes only a small part of K^J.
#include "codec/decode/Decoder.h"
#include "codec/decode/IncrementalSynthesis.h"
#include "format/MrmReader.h"
#include "support/RunCli.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

using namespace mrmesh;
using namespace mrmesh::decode;
using namespace mrmesh::test;
namespace fs = std::filesystem;

namespace {

format::MrmFile encoded(const std::string& wavelet) {
    const fs::path out = scratchDir("incremental") / ("spot_" + wavelet + ".mrm");
    CliResult r = runCli({"encode", std::string(MRMESH_SOURCE_DIR) + "/data/spot.obj", out.string(), "--eps1",
                          "1%", "--eps2", "0.3%", "--wavelet", wavelet, "--quiet"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    std::ifstream in(out, std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                          std::istreambuf_iterator<char>()};
    format::MrmFile f;
    REQUIRE(format::readMrm(bytes.data(), bytes.size(), f).ok());
    return f;
}

struct Written {
    std::vector<double> positions;
    std::vector<std::uint32_t> indices;
};

Written written(const LodDecoder& d) {
    Written w;
    w.positions.resize(3 * d.vertexCount());
    w.indices.resize(3 * d.triangleCount());
    d.writePositions(w.positions.data());
    d.writeIndices(w.indices.data());
    return w;
}

double diagonalOf(const format::MrmFile& f) {
    double s = 0;
    for (int a = 0; a < 3; ++a) s += std::pow(f.header.boxMax[a] - f.header.boxMin[a], 2);
    return std::sqrt(s);
}

} // namespace

TEST_CASE("incrementalMovesGiveTheMeshOfAFreshDecodeOnRandomWalks") {
    for (const std::string wavelet : {"lifted", "lazy"}) {
        CAPTURE(wavelet);
        const format::MrmFile f = encoded(wavelet);
        const std::uint32_t K = f.reachedCheckpoint;
        REQUIRE(K >= 4);
        const double tolerance = 1e-12 * diagonalOf(f);
        IncrementalSynthesis cache;
        std::mt19937 rng(11);
        double worst = 0;
        for (int move = 0; move < 150; ++move) { // past kMovesBeforeRefresh twice
            const std::uint32_t k = move < 3 ? std::uint32_t(move) : std::uint32_t(rng() % (K + 1));
            for (bool adaptive : {true, false}) {
                CAPTURE(move);
                CAPTURE(k);
                CAPTURE(adaptive);
                LodRequest request;
                request.mode = LodMode::Checkpoint;
                request.checkpoint = k;
                DecodeOptions options;
                options.adaptive = adaptive;
                LodDecoder fresh, moved;
                REQUIRE(fresh.prepare(f, request, options).ok());
                REQUIRE(moved.prepare(f, request, options, cache).ok());
                CHECK(moved.checkpoint() == k);
                CHECK(moved.level() == fresh.level());
                CHECK(moved.errorBound() == fresh.errorBound());
                const Written a = written(fresh), b = written(moved);
                REQUIRE(a.indices == b.indices);
                REQUIRE(a.positions.size() == b.positions.size());
                for (std::size_t i = 0; i < a.positions.size(); ++i)
                    worst = std::max(worst, std::abs(a.positions[i] - b.positions[i]));
            }
        }
        MESSAGE(wavelet << ": largest difference from fresh decodes " << worst << " (diagonal "
                        << diagonalOf(f) << ")");
        CHECK(worst <= tolerance);
        // The uniform K^level modes go through the cache too.
        for (int level = 0; level <= f.header.levels; ++level) {
            LodRequest request;
            request.mode = LodMode::Level;
            request.level = level;
            LodDecoder fresh, moved;
            REQUIRE(fresh.prepare(f, request).ok());
            REQUIRE(moved.prepare(f, request, {}, cache).ok());
            CHECK(written(fresh).indices == written(moved).indices);
        }
    }
}

TEST_CASE("incrementalMoveByOneFineSegmentChangesOnlyItsSupport") {
    const format::MrmFile f = encoded("lifted");
    const std::uint32_t K = f.reachedCheckpoint;
    IncrementalSynthesis cache;
    LodRequest request;
    request.mode = LodMode::Checkpoint;
    request.checkpoint = K - 1;
    LodDecoder d;
    REQUIRE(d.prepare(f, request, {}, cache).ok());
    const std::uint64_t all = cache.positions().size();
    CHECK(cache.lastChanged() == all); // the first move synthesizes everything
    request.checkpoint = K;
    REQUIRE(d.prepare(f, request, {}, cache).ok());
    const std::uint64_t changed = cache.lastChanged();
    const std::uint64_t now = cache.positions().size(); // K^held may have deepened
    MESSAGE("the last segment (" << f.segments[K - 1].edges.size() << " coefficients at level "
                                 << int(f.segments[K - 1].level) << ") changed " << changed << " of " << now
                                 << " vertices of K^" << cache.held());
    CHECK(changed > 0);
    CHECK(changed < now / 2);
    // And back: removing it restores the previous positions to rounding.
    LodDecoder fresh;
    request.checkpoint = K - 1;
    REQUIRE(fresh.prepare(f, request).ok());
    REQUIRE(d.prepare(f, request, {}, cache).ok());
    CHECK(cache.lastChanged() == changed);
    const Written a = written(fresh), b = written(d);
    REQUIRE(a.positions.size() == b.positions.size());
    for (std::size_t i = 0; i < a.positions.size(); ++i)
        CHECK(std::abs(a.positions[i] - b.positions[i]) <= 1e-12 * diagonalOf(f));
}
