// The decoder's C API (codec/decode/mrmesh_decoder.h) as a renderer uses it: streaming in any
// chunking agrees with readMrm on every prefix, geomorphs start on the coarse surface and end
// on the fine one, the memory limit and max_faces are honoured without breaking the decoder,
// and every truncation gives its last complete checkpoint. (tests/c_api/ drives the same API
// from C, linked with the decoder library alone.)
#include "mrmesh_decoder.h"

#include "format/MrmReader.h"
#include "measure/DistanceToSurface.h"
#include "support/RunCli.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <thread>

using namespace mrmesh;
using namespace mrmesh::test;
namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> encodedBytes(const char* mesh, const char* eps1, const char* eps2) {
    const fs::path out = scratchDir("c_api") / (std::string(mesh) + eps1 + eps2 + ".mrm");
    if (!fs::exists(out)) {
        CliResult r = runCli({"encode", std::string(MRMESH_SOURCE_DIR) + "/data/" + mesh, out.string(),
                              "--eps1", eps1, "--eps2", eps2, "--quiet"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
    }
    std::ifstream in(out, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Decoder {
    mrm_decoder* d = nullptr;
    explicit Decoder(const mrm_decoder_options* o = nullptr) { REQUIRE(mrm_decoder_create(o, &d) == MRM_OK); }
    ~Decoder() { mrm_decoder_destroy(d); }
    operator mrm_decoder*() const { return d; }
};

mrm_file_info fileInfo(mrm_decoder* d) {
    mrm_file_info info{};
    REQUIRE(mrm_decoder_file_info(d, &info) == MRM_OK);
    return info;
}

struct Mesh {
    mrm_mesh_info info{};
    std::vector<double> positions;
    std::vector<std::uint32_t> indices;
};

Mesh written(mrm_decoder* d, const mrm_mesh_info& info) {
    Mesh m;
    m.info = info;
    m.positions.resize(3 * info.vertex_count);
    m.indices.resize(3 * info.triangle_count);
    REQUIRE(mrm_decoder_write_positions_f64(d, m.positions.data(), m.positions.size()) == MRM_OK);
    REQUIRE(mrm_decoder_write_indices(d, m.indices.data(), m.indices.size()) == MRM_OK);
    return m;
}

Mesh decodeCheckpoint(mrm_decoder* d, std::uint32_t k) {
    mrm_lod_request r{};
    r.mode = MRM_LOD_CHECKPOINT;
    r.checkpoint = k;
    mrm_mesh_info info{};
    const mrm_result result = mrm_decoder_decode(d, &r, &info);
    INFO(mrm_decoder_message(d));
    REQUIRE(result == MRM_OK);
    return written(d, info);
}

TriangleMesh meshOf(const Mesh& m) {
    TriangleMesh t;
    for (std::size_t v = 0; v < m.positions.size() / 3; ++v)
        t.positions.push_back({m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]});
    for (std::size_t i = 0; i < m.indices.size(); i += 3)
        t.triangles.push_back(
            {VertexId(m.indices[i]), VertexId(m.indices[i + 1]), VertexId(m.indices[i + 2])});
    return t;
}

struct Counter {
    std::size_t live = 0, peak = 0;
};
void* countedAllocate(void* user, std::size_t size) {
    auto* c = static_cast<Counter*>(user);
    void* p = std::malloc(size ? size : 1);
    if (p) c->peak = std::max(c->peak, c->live += size);
    return p;
}
void countedDeallocate(void* user, void* p, std::size_t size) {
    static_cast<Counter*>(user)->live -= size;
    std::free(p);
}

} // namespace

TEST_CASE("cApiStreamingInAnyChunkingReachesWhatReadMrmReachesOnEveryPrefix") {
    const std::vector<std::uint8_t> bytes = encodedBytes("spot.obj", "1%", "0.5%");
    std::mt19937 rng(3);
    for (int chunking : {1, 7, 4096, -1}) { // -1: random pieces of 1..300 bytes
        CAPTURE(chunking);
        Decoder d;
        std::size_t at = 0;
        std::uint32_t lastReached = 0;
        while (at < bytes.size()) {
            const std::size_t piece =
                std::min(bytes.size() - at, chunking > 0 ? std::size_t(chunking) : 1 + rng() % 300);
            const mrm_result r = mrm_decoder_feed(d, bytes.data() + at, piece);
            at += piece;
            format::MrmFile prefix;
            const format::Status s = format::readMrm(bytes.data(), at, prefix);
            if (s.code == format::StatusCode::Truncated) {
                REQUIRE(r == MRM_NEED_MORE_DATA);
                continue;
            }
            REQUIRE(s.ok());
            REQUIRE(r == MRM_OK);
            const mrm_file_info info = fileInfo(d);
            CHECK(info.reached_checkpoint == prefix.reachedCheckpoint);
            CHECK(info.reached_checkpoint >= lastReached);
            CHECK(info.bytes_received == at);
            lastReached = info.reached_checkpoint;
        }
        CHECK(mrm_decoder_finish(d) == MRM_OK);
        const mrm_file_info info = fileInfo(d);
        CHECK(info.complete == 1);
        CHECK(info.reached_checkpoint + 1 == info.checkpoints);
    }
}

TEST_CASE("cApiEveryTruncationDecodesItsLastCompleteCheckpointOrAsksForMoreData") {
    const std::vector<std::uint8_t> bytes = encodedBytes("cat_head.obj", "1%", "0.5%");
    for (std::size_t n = 0; n <= bytes.size(); ++n) {
        CAPTURE(n);
        Decoder d;
        const mrm_result fed = mrm_decoder_feed(d, bytes.data(), n);
        const mrm_result finished = mrm_decoder_finish(d);
        format::MrmFile prefix;
        const format::Status s = format::readMrm(bytes.data(), n, prefix);
        if (!s.ok()) {
            REQUIRE(s.code == format::StatusCode::Truncated);
            CHECK(fed == MRM_NEED_MORE_DATA);
            CHECK(finished == MRM_NEED_MORE_DATA);
            continue;
        }
        REQUIRE(fed == MRM_OK);
        REQUIRE(finished == MRM_OK);
        mrm_lod_request r{};
        r.mode = MRM_LOD_COMPLETE;
        mrm_mesh_info mesh{};
        REQUIRE(mrm_decoder_decode(d, &r, &mesh) == MRM_OK);
        CHECK(mesh.checkpoint == prefix.reachedCheckpoint);
        CHECK(mesh.triangle_count == prefix.checkpoints[prefix.reachedCheckpoint].faces);
        // A byte budget gives the last checkpoint within it.
        r.mode = MRM_LOD_BYTES;
        r.bytes = n;
        REQUIRE(mrm_decoder_decode(d, &r, &mesh) == MRM_OK);
        CHECK(mesh.checkpoint == prefix.reachedCheckpoint);
    }
}

TEST_CASE("cApiGeomorphStartsOnTheCoarseSurfaceAndEndsOnTheFineOne") {
    const std::vector<std::uint8_t> bytes = encodedBytes("spot.obj", "1%", "0.5%");
    Decoder d;
    REQUIRE(mrm_decoder_feed(d, bytes.data(), bytes.size()) == MRM_OK);
    const mrm_file_info info = fileInfo(d);
    const double diagonal = std::sqrt(std::pow(info.box_max[0] - info.box_min[0], 2) +
                                      std::pow(info.box_max[1] - info.box_min[1], 2) +
                                      std::pow(info.box_max[2] - info.box_min[2], 2));
    const std::uint32_t fine = info.reached_checkpoint;
    for (std::uint32_t coarse : {0u, fine / 2, fine}) {
        CAPTURE(coarse);
        const Mesh coarseMesh = decodeCheckpoint(d, coarse);
        const DistanceToSurface coarseSurface(meshOf(coarseMesh), "coarse");
        const Mesh fineMesh = decodeCheckpoint(d, fine);
        mrm_mesh_info morph{};
        REQUIRE(mrm_decoder_decode_morph(d, coarse, fine, &morph) == MRM_OK);
        CHECK(morph.triangle_count == fineMesh.info.triangle_count);
        CHECK(morph.vertex_count == fineMesh.info.vertex_count);
        const std::size_t n = 3 * morph.vertex_count;
        std::vector<float> t0(n), t1(n), half(n);
        REQUIRE(mrm_decoder_write_morph_positions(d, 0.0f, t0.data(), n) == MRM_OK);
        REQUIRE(mrm_decoder_write_morph_positions(d, 1.0f, t1.data(), n) == MRM_OK);
        REQUIRE(mrm_decoder_write_morph_positions(d, 0.5f, half.data(), n) == MRM_OK);
        double offCoarse = 0, offFine = 0, offMiddle = 0;
        for (std::size_t v = 0; v < n / 3; ++v) {
            const Vec3 p0(t0[3 * v], t0[3 * v + 1], t0[3 * v + 2]);
            offCoarse = std::max(offCoarse, coarseSurface.distance(p0));
            for (int a = 0; a < 3; ++a) {
                offFine = std::max(offFine, std::abs(double(t1[3 * v + a]) - fineMesh.positions[3 * v + a]));
                offMiddle =
                    std::max(offMiddle, std::abs(double(half[3 * v + a]) -
                                                 0.5 * (double(t0[3 * v + a]) + double(t1[3 * v + a]))));
            }
        }
        // Float output: a few units of float rounding of the model's size.
        CHECK(offCoarse <= 1e-6 * diagonal);
        CHECK(offFine <= 1e-6 * diagonal);
        CHECK(offMiddle <= 1e-6 * diagonal);
    }
    CHECK(mrm_decoder_decode_morph(d, fine, 0, nullptr) == MRM_ERROR_BAD_ARGUMENT);
}

TEST_CASE("cApiMemoryLimitIsHonouredAndLeavesTheDecoderUsable") {
    const std::vector<std::uint8_t> bytes = encodedBytes("spot.obj", "1%", "0.5%");
    Counter unlimited;
    mrm_allocator allocator{countedAllocate, countedDeallocate, &unlimited};
    mrm_decoder_options options{};
    options.allocator = &allocator;
    std::size_t fedPeak = 0;
    {
        Decoder d(&options);
        REQUIRE(mrm_decoder_feed(d, bytes.data(), bytes.size()) == MRM_OK);
        fedPeak = unlimited.live;
        decodeCheckpoint(d, fileInfo(d).reached_checkpoint);
    }
    CHECK(unlimited.live == 0);
    REQUIRE(unlimited.peak > fedPeak);

    // A limit between what the file needs and what its finest decode needs.
    Counter limited;
    allocator.user = &limited;
    options.memory_limit = (fedPeak + unlimited.peak) / 2;
    {
        Decoder d(&options);
        REQUIRE(mrm_decoder_feed(d, bytes.data(), bytes.size()) == MRM_OK);
        mrm_lod_request r{};
        r.mode = MRM_LOD_COMPLETE;
        mrm_mesh_info mesh{};
        CHECK(mrm_decoder_decode(d, &r, &mesh) == MRM_ERROR_OUT_OF_MEMORY);
        CHECK(std::string(mrm_decoder_message(d)).find("memory") != std::string::npos);
        CHECK(limited.peak <= options.memory_limit);
        const Mesh base = decodeCheckpoint(d, 0); // still usable for what fits
        CHECK(base.info.triangle_count > 0);
    }
    CHECK(limited.live == 0);
}

TEST_CASE("cApiMaxFacesCapsDecodesButKeepsTheCheckpointsWithinIt") {
    const std::vector<std::uint8_t> bytes = encodedBytes("spot.obj", "1%", "0.5%");
    mrm_decoder_options options{};
    options.max_faces = 1000;
    Decoder d(&options);
    REQUIRE(mrm_decoder_feed(d, bytes.data(), bytes.size()) == MRM_OK);
    const mrm_file_info info = fileInfo(d);
    bool refused = false, decoded = false;
    for (std::uint32_t k = 0; k <= info.reached_checkpoint; ++k) {
        mrm_lod_request r{};
        r.mode = MRM_LOD_CHECKPOINT;
        r.checkpoint = k;
        mrm_mesh_info mesh{};
        const mrm_result result = mrm_decoder_decode(d, &r, &mesh);
        CHECK((result == MRM_OK || result == MRM_ERROR_LIMIT));
        if (result == MRM_OK) {
            CHECK(!refused); // coarser checkpoints need smaller hierarchies
            const std::uint64_t hierarchyFaces = std::uint64_t(info.base_faces) << (2 * mesh.level);
            CHECK(hierarchyFaces <= 1000);
            decoded = true;
        } else {
            refused = true;
        }
    }
    CHECK(decoded);
    CHECK(refused);
}

TEST_CASE("cApiRejectsBadArgumentsWithoutTouchingTheDecoder") {
    mrm_decoder* none = nullptr;
    CHECK(mrm_decoder_create(nullptr, nullptr) == MRM_ERROR_BAD_ARGUMENT);
    mrm_allocator half{countedAllocate, nullptr, nullptr};
    mrm_decoder_options options{};
    options.allocator = &half;
    CHECK(mrm_decoder_create(&options, &none) == MRM_ERROR_BAD_ARGUMENT);
    CHECK(none == nullptr);
    CHECK(mrm_decoder_feed(nullptr, "x", 1) == MRM_ERROR_BAD_ARGUMENT);
    Decoder d;
    CHECK(mrm_decoder_feed(d, nullptr, 4) == MRM_ERROR_BAD_ARGUMENT);
    mrm_lod_request r{};
    CHECK(mrm_decoder_decode(d, &r, nullptr) == MRM_NEED_MORE_DATA); // nothing fed yet
    float out[3];
    CHECK(mrm_decoder_write_positions(d, out, 3) == MRM_ERROR_BAD_ARGUMENT); // nothing decoded
    const std::vector<std::uint8_t> bytes = encodedBytes("cat_head.obj", "1%", "0.5%");
    REQUIRE(mrm_decoder_feed(d, bytes.data(), bytes.size()) == MRM_OK);
    r.mode = 99;
    CHECK(mrm_decoder_decode(d, &r, nullptr) == MRM_ERROR_BAD_ARGUMENT);
    r.mode = MRM_LOD_CHECKPOINT;
    r.checkpoint = 1u << 30;
    CHECK(mrm_decoder_decode(d, &r, nullptr) == MRM_ERROR_BAD_REQUEST);
    r.mode = MRM_LOD_TOLERANCE;
    r.tolerance = std::nan("");
    CHECK(mrm_decoder_decode(d, &r, nullptr) == MRM_ERROR_BAD_ARGUMENT);
    mrm_checkpoint_info cp{};
    CHECK(mrm_decoder_checkpoint_info(d, fileInfo(d).checkpoints, &cp) == MRM_ERROR_BAD_ARGUMENT);
}

TEST_CASE("cApiSeparateDecodersRunConcurrentlyOnTwoThreads") {
    const std::vector<std::uint8_t> bytes = encodedBytes("spot.obj", "1%", "0.5%");
    auto run = [&](std::vector<double>& positions, Counter& counter) {
        mrm_allocator allocator{countedAllocate, countedDeallocate, &counter};
        mrm_decoder_options options{};
        options.allocator = &allocator;
        mrm_decoder* d = nullptr;
        if (mrm_decoder_create(&options, &d) != MRM_OK) return;
        for (std::size_t at = 0; at < bytes.size(); at += 97) {
            if (mrm_decoder_feed(d, bytes.data() + at, std::min<std::size_t>(97, bytes.size() - at)) !=
                MRM_OK)
                continue;
            mrm_lod_request r{};
            r.mode = MRM_LOD_COMPLETE;
            mrm_mesh_info mesh{};
            if (mrm_decoder_decode(d, &r, &mesh) != MRM_OK) break;
            positions.assign(3 * mesh.vertex_count, 0);
            mrm_decoder_write_positions_f64(d, positions.data(), positions.size());
        }
        mrm_decoder_destroy(d);
    };
    std::vector<double> a, b, alone;
    Counter ca, cb, calone;
    std::thread first(run, std::ref(a), std::ref(ca)), second(run, std::ref(b), std::ref(cb));
    first.join();
    second.join();
    run(alone, calone);
    REQUIRE(!alone.empty());
    CHECK(a == alone);
    CHECK(b == alone);
    // Each decoder's allocations went through its own hook only (the scope is per thread).
    CHECK(ca.peak == calone.peak);
    CHECK(cb.peak == calone.peak);
    CHECK(ca.live == 0);
    CHECK(cb.live == 0);
}
