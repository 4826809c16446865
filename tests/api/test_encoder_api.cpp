// The C++ encoder API as a consumer sees it: this executable includes only the public headers
// (<mrmesh/encoder.h>, <mrmesh_decoder.h>) and links mrmesh::encoder, nothing internal.
#include "format/ByteIO.h"
#include <doctest/doctest.h>

#include <mrmesh/encoder.h>
#include <mrmesh_decoder.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Arrays {
    std::vector<double> positions;
    std::vector<std::uint32_t> indices;
    std::size_t vertices() const { return positions.size() / 3; }
    std::size_t triangles() const { return indices.size() / 3; }
};

// data/cat_head.obj holds only "v x y z" and "f a b c" lines (and comments).
Arrays readCatHead() {
    Arrays a;
    std::ifstream in(std::string(MRMESH_SOURCE_DIR) + "/data/cat_head.obj");
    REQUIRE(in);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string tag;
        s >> tag;
        if (tag == "v") {
            double x, y, z;
            s >> x >> y >> z;
            a.positions.insert(a.positions.end(), {x, y, z});
        } else if (tag == "f") {
            std::uint32_t i, j, k;
            s >> i >> j >> k;
            a.indices.insert(a.indices.end(), {i - 1, j - 1, k - 1});
        }
    }
    return a;
}

mrmesh::EncoderOptions catOptions() {
    mrmesh::EncoderOptions o;
    o.eps1 = mrmesh::Tolerance::percent(1);
    o.eps2 = mrmesh::Tolerance::percent(0.5);
    o.name = "cat_head.obj";
    return o;
}

std::vector<std::uint8_t> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Decoded {
    mrm_file_info file{};
    std::vector<mrm_checkpoint_info> checkpoints;
    mrm_mesh_info mesh{};
};

Decoded decodeAll(const std::vector<std::uint8_t>& bytes) {
    Decoded d;
    mrm_decoder* decoder = nullptr;
    REQUIRE(mrm_decoder_create(nullptr, &decoder) == MRM_OK);
    REQUIRE(mrm_decoder_feed(decoder, bytes.data(), bytes.size()) == MRM_OK);
    REQUIRE(mrm_decoder_file_info(decoder, &d.file) == MRM_OK);
    d.checkpoints.resize(d.file.checkpoints);
    for (std::uint32_t k = 0; k < d.file.checkpoints; ++k)
        REQUIRE(mrm_decoder_checkpoint_info(decoder, k, &d.checkpoints[k]) == MRM_OK);
    mrm_lod_request request{};
    request.mode = MRM_LOD_COMPLETE;
    REQUIRE(mrm_decoder_decode(decoder, &request, &d.mesh) == MRM_OK);
    mrm_decoder_destroy(decoder);
    return d;
}

} // namespace

TEST_CASE("encoderApiWritesTheClisBytesAndStats") {
    const Arrays cat = readCatHead();
    REQUIRE(cat.triangles() == 248);
    const mrmesh::EncoderResult r = mrmesh::encode(cat.positions.data(), cat.vertices(), cat.indices.data(),
                                                   cat.triangles(), catOptions());
    REQUIRE_MESSAGE(r.ok(), r.message);
    CHECK(r.message.empty());
    const std::string out = std::string(MRMESH_TEST_OUTPUT_DIR) + "/api_cat_head.mrm";
    const std::string command = std::string("\"") + MRMESH_CLI_PATH + "\" --quiet encode \"" +
                                MRMESH_SOURCE_DIR + "/data/cat_head.obj\" \"" + out +
                                "\" --eps1 1% --eps2 0.5%";
    REQUIRE(std::system(command.c_str()) == 0);
    CHECK(r.bytes == readBytes(out));

    // The statistics describe the file the decoder reads.
    const mrmesh::EncoderStats& s = r.stats;
    const Decoded d = decodeAll(r.bytes);
    CHECK(s.bytes == r.bytes.size());
    CHECK(s.baseFaces == d.file.base_faces);
    CHECK(s.baseVertices == d.file.base_vertices);
    CHECK(s.level == int(d.file.levels));
    CHECK(s.coefficients == d.file.coefficients);
    // The stats keep the exact ε1 and the requested ε2; the file stores both rounded up to
    // binary32 (FORMAT.md §4).
    CHECK(d.file.eps1 == double(mrmesh::format::roundUpToFloat(s.eps1)));
    CHECK(d.file.eps2 == double(mrmesh::format::roundUpToFloat(s.eps2)));
    REQUIRE(s.checkpoints.size() == d.checkpoints.size());
    for (std::size_t k = 0; k < s.checkpoints.size(); ++k) {
        CHECK(s.checkpoints[k].bytes == d.checkpoints[k].end_offset);
        CHECK(s.checkpoints[k].faces == d.checkpoints[k].faces);
        CHECK(s.checkpoints[k].vertices == d.checkpoints[k].vertices);
        CHECK(s.checkpoints[k].coefficients == d.checkpoints[k].coefficients);
        CHECK(s.checkpoints[k].level == d.checkpoints[k].level);
        CHECK(s.checkpoints[k].errorBound == d.checkpoints[k].error_bound);
    }
    CHECK(s.errorBound == d.mesh.error_bound);
    CHECK(s.faces == d.mesh.triangle_count);
    CHECK(s.errorBound <= s.eps1 + s.eps2);
    CHECK(s.eps1 <= s.eps1Requested);
    CHECK(s.eps1Requested == doctest::Approx(0.01 * s.diagonal).epsilon(1e-15));
    CHECK(s.inputFaces == 248);
    CHECK(s.remeshFaces == std::uint64_t(s.baseFaces) << (2 * s.level));
    CHECK(s.seconds.count("total") == 1);
    CHECK(s.seconds.count("clean") == 1);
}

TEST_CASE("encoderApiTakesFloatPositionsExactly") {
    const Arrays cat = readCatHead();
    std::vector<float> single(cat.positions.begin(), cat.positions.end());
    std::vector<double> widened(single.begin(), single.end());
    const auto a =
        mrmesh::encode(single.data(), cat.vertices(), cat.indices.data(), cat.triangles(), catOptions());
    const auto b =
        mrmesh::encode(widened.data(), cat.vertices(), cat.indices.data(), cat.triangles(), catOptions());
    REQUIRE(a.ok());
    CHECK(a.bytes == b.bytes);
}

TEST_CASE("encoderApiReportsEveryFailureAsAStatusWithTheClisMessage") {
    const Arrays cat = readCatHead();
    auto encodeWith = [&](const mrmesh::EncoderOptions& o) {
        return mrmesh::encode(cat.positions.data(), cat.vertices(), cat.indices.data(), cat.triangles(), o);
    };
    mrmesh::EncoderOptions o = catOptions();
    o.maxLevel = 13;
    mrmesh::EncoderResult r = encodeWith(o);
    CHECK(r.status == mrmesh::EncoderStatus::InvalidArgument);
    CHECK(r.message == "max_level must be between 0 and 12");
    CHECK(r.bytes.empty());
    o = catOptions();
    o.eps1 = mrmesh::Tolerance::length(0);
    r = encodeWith(o);
    CHECK(r.status == mrmesh::EncoderStatus::InvalidArgument);
    CHECK(r.message == "eps1 must be positive");
    o = catOptions();
    o.featureAngleDegrees = 180;
    CHECK(encodeWith(o).status == mrmesh::EncoderStatus::InvalidArgument);

    // (CannotEncode, ε1 not met by level maxLevel, needs a mesh the remesher cannot refine
    // its base complex for: the small meshes here always can.)

    // The mesh's faults.
    Arrays bad = cat;
    bad.positions[4] = std::numeric_limits<double>::quiet_NaN();
    r = mrmesh::encode(bad.positions.data(), bad.vertices(), bad.indices.data(), bad.triangles(),
                       catOptions());
    CHECK(r.status == mrmesh::EncoderStatus::InvalidMesh);
    CHECK(r.message.find("vertex 1") != std::string::npos);
    bad = cat;
    bad.indices[7] = std::uint32_t(cat.vertices());
    r = mrmesh::encode(bad.positions.data(), bad.vertices(), bad.indices.data(), bad.triangles(),
                       catOptions());
    CHECK(r.status == mrmesh::EncoderStatus::InvalidMesh);
    r = mrmesh::encode(cat.positions.data(), cat.vertices(), cat.indices.data(), 0, catOptions());
    CHECK(r.status == mrmesh::EncoderStatus::InvalidMesh);
    CHECK(r.message == "input: no faces left after cleaning");
    bad = cat;
    for (double& x : bad.positions) x *= 1e300;
    r = mrmesh::encode(bad.positions.data(), bad.vertices(), bad.indices.data(), bad.triangles(),
                       catOptions());
    CHECK(r.status == mrmesh::EncoderStatus::InvalidMesh);
    CHECK(r.message ==
          "input: the bounding-box diagonal overflows double precision (coordinates near 1e308)");
    r = mrmesh::encode(static_cast<const double*>(nullptr), 3, cat.indices.data(), 1, catOptions());
    CHECK(r.status == mrmesh::EncoderStatus::InvalidArgument);
    CHECK(std::string(mrmesh::encoderStatusName(r.status)) == "InvalidArgument");
}

TEST_CASE("encoderApiProgressAndCancellation") {
    const Arrays cat = readCatHead();
    mrmesh::EncoderOptions o = catOptions();
    std::vector<std::string> stages;
    o.progress = [&](const std::string& stage) {
        stages.push_back(stage);
        return true;
    };
    REQUIRE(
        mrmesh::encode(cat.positions.data(), cat.vertices(), cat.indices.data(), cat.triangles(), o).ok());
    REQUIRE(stages.size() >= 5);
    CHECK(stages.front() == "cleaning");
    CHECK(stages.back() == "writing the stream");

    // Returning false at a stage stops there.
    std::vector<std::string> seen;
    o.progress = [&](const std::string& stage) {
        seen.push_back(stage);
        return stage != "wavelet analysis";
    };
    mrmesh::EncoderResult r =
        mrmesh::encode(cat.positions.data(), cat.vertices(), cat.indices.data(), cat.triangles(), o);
    CHECK(r.status == mrmesh::EncoderStatus::Cancelled);
    CHECK(r.message == "cancelled by the progress callback at 'wavelet analysis'");
    CHECK(seen.back() == "wavelet analysis");
    CHECK(r.bytes.empty());

    // The flag, set from the callback here (from another thread in real use).
    std::atomic<bool> cancel{false};
    o.progress = [&](const std::string& stage) {
        if (stage == "L-infinity compression") cancel = true;
        return true;
    };
    o.cancel = &cancel;
    r = mrmesh::encode(cat.positions.data(), cat.vertices(), cat.indices.data(), cat.triangles(), o);
    CHECK(r.status == mrmesh::EncoderStatus::Cancelled);
    CHECK(r.message == "cancelled at 'L-infinity compression'");

    // An exception of the callback does not escape encode.
    o.cancel = nullptr;
    o.progress = [](const std::string&) -> bool { throw std::runtime_error("no"); };
    r = mrmesh::encode(cat.positions.data(), cat.vertices(), cat.indices.data(), cat.triangles(), o);
    CHECK(r.status == mrmesh::EncoderStatus::Cancelled);
    CHECK(r.message == "cancelled: the progress callback threw: no");
}
