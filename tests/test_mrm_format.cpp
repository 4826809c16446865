// The .mrm container (spec/FORMAT.md §2-§8, §13): byte primitives, CRC-32, the writer's
// validation, exact round trips, and the reader's rule checks, each on a small hand-built
// file with one rule broken at a time (CRCs recomputed, so the rule itself is what fails).
#include "format/BaseComplexCoding.h"
#include "format/ByteIO.h"
#include "format/ChunkLayout.h"
#include "format/CoefficientCoding.h"
#include "format/Crc32.h"
#include "format/MrmReader.h"
#include "format/MrmWriter.h"
#include "support/MrmFixtures.h"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <regex>
#include <sstream>
#include <string>

using namespace mrmesh::format;
using namespace mrmesh::test;

namespace {

Status readBytes(const std::vector<std::uint8_t>& bytes, MrmFile& out, const ReadOptions& options = {}) {
    return readMrm(bytes.data(), bytes.size(), out, options);
}

StatusCode readCode(const std::vector<std::uint8_t>& bytes, const ReadOptions& options = {}) {
    MrmFile out;
    return readBytes(bytes, out, options).code;
}

// The valid octahedron file with one chunk's payload edited, CRCs and CKPT offsets redone.
std::vector<std::uint8_t> withChunk(const ChunkType& type, std::size_t nth,
                                    const std::function<void(std::vector<std::uint8_t>&)>& edit,
                                    bool fixOffsets = true) {
    auto chunks = splitChunks(writeOrFail(octahedronFile()));
    edit(chunks[findChunk(chunks, type, nth)].payload);
    return joinChunks(chunks, fixOffsets);
}

// HEAD of the octahedron file (J = 2, one-byte varints): wavelet, J, m, r, S at 0-4; the box
// as f32 at 5-28; epsilon1 at 29 and epsilon2 at 33 (f32); origin at 37, 45, 53 and baseStep
// at 61 (f64); level 0's flag at 69 and step at 70, level 1's at 78 and 79. 87 bytes.
constexpr std::size_t kHeadBoxMin = 5, kHeadBoxMax = 17, kHeadEpsilon1 = 29, kHeadEpsilon2 = 33,
                      kHeadOrigin = 37, kHeadBaseStep = 61, kHeadFlag0 = 69, kHeadStep0 = 70, kHeadStep1 = 79;

std::vector<std::uint8_t> withHeadF64(std::size_t at, double v) {
    return withChunk(kHead, 0, [&](auto& p) { putF64(p, at, v); });
}
std::vector<std::uint8_t> withHeadF32(std::size_t at, float v) {
    return withChunk(kHead, 0, [&](auto& p) { putF32(p, at, v); });
}
// HEAD with the varint at `at` (one byte in the fixture) replaced by v.
std::vector<std::uint8_t> withHeadVarint(std::size_t at, std::uint32_t v) {
    return withChunk(kHead, 0, [&](auto& p) {
        std::vector<std::uint8_t> b;
        ByteWriter(b).varint(v);
        p.erase(p.begin() + std::ptrdiff_t(at));
        p.insert(p.begin() + std::ptrdiff_t(at), b.begin(), b.end());
    });
}

// The octahedron file with its checkpoint table edited as records (offsets left as edited).
std::vector<std::uint8_t> withCheckpoints(const std::function<void(std::vector<CheckpointRecord>&)>& edit) {
    return withChunk(
        kCkpt, 0,
        [&](auto& p) {
            std::vector<CheckpointRecord> records;
            REQUIRE(parseCheckpointTable(p, records));
            edit(records);
            p = checkpointTable(records);
        },
        false);
}

// Bit patterns, not values: the round trip is exact, and NaN must compare equal to itself here.
std::uint64_t bits(double v) {
    return std::bit_cast<std::uint64_t>(v);
}
std::array<std::uint64_t, 3> bits(const std::array<double, 3>& v) {
    return {bits(v[0]), bits(v[1]), bits(v[2])};
}
std::vector<std::uint64_t> bits(const std::vector<double>& v) {
    std::vector<std::uint64_t> b;
    for (double d : v) b.push_back(bits(d));
    return b;
}

void checkSameFile(const MrmFile& a, const MrmFile& b) {
    const Header &x = a.header, &y = b.header;
    CHECK(x.wavelet == y.wavelet);
    CHECK(x.levels == y.levels);
    CHECK(x.baseVertexCount == y.baseVertexCount);
    CHECK(x.baseFaceCount == y.baseFaceCount);
    CHECK(x.componentCount == y.componentCount);
    CHECK(x.segmentCount == y.segmentCount);
    CHECK(x.coefficientCount == y.coefficientCount);
    CHECK(bits(x.boxMin) == bits(y.boxMin));
    CHECK(bits(x.boxMax) == bits(y.boxMax));
    CHECK(bits(x.epsilon1) == bits(y.epsilon1));
    CHECK(bits(x.epsilon2) == bits(y.epsilon2));
    CHECK(bits(x.origin) == bits(y.origin));
    CHECK(bits(x.baseStep) == bits(y.baseStep));
    CHECK(bits(x.levelStep) == bits(y.levelStep));
    CHECK(a.base.faces == b.base.faces);
    CHECK(a.base.positions == b.base.positions);
    REQUIRE(a.checkpoints.size() == b.checkpoints.size());
    for (std::size_t k = 0; k < a.checkpoints.size(); ++k) {
        const Checkpoint &p = a.checkpoints[k], &q = b.checkpoints[k];
        CHECK(p.endOffset == q.endOffset);
        CHECK(p.coefficients == q.coefficients);
        CHECK(p.faces == q.faces);
        CHECK(p.vertices == q.vertices);
        CHECK(p.level == q.level);
        CHECK(bits(p.errorBound) == bits(q.errorBound));
    }
    REQUIRE(a.segments.size() == b.segments.size());
    for (std::size_t i = 0; i < a.segments.size(); ++i) {
        CHECK(a.segments[i].level == b.segments[i].level);
        CHECK(a.segments[i].edges == b.segments[i].edges);
        CHECK(a.segments[i].values == b.segments[i].values);
    }
    CHECK(a.name == b.name);
}

bool readsVarint(std::vector<std::uint8_t> bytes, std::uint32_t& v, std::string& why) {
    ByteReader r(bytes.data(), bytes.size());
    const bool ok = r.varint(v);
    why = r.error();
    if (ok)
        CHECK(r.atEnd());
    else
        CHECK(r.position() == 0);
    return ok;
}

} // namespace

TEST_CASE("mrmCrc32OfAscii123456789IsTheCheckValueCbf43926") {
    const std::string s = "123456789";
    const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
    CHECK(crc32(p, s.size()) == 0xCBF43926u);
    CHECK(crc32(p + 4, 5, crc32(p, 4)) == 0xCBF43926u); // chaining covers type + payload
    CHECK(crc32(nullptr, 0) == 0u);
}

TEST_CASE("mrmVarintWritesEdgeValuesMinimallyAndReadsThemBack") {
    for (std::uint32_t v : {0u, 1u, 127u, 128u, 16383u, 16384u, (1u << 28) - 1, 1u << 28, 0xFFFFFFFFu}) {
        std::vector<std::uint8_t> b;
        ByteWriter(b).varint(v);
        const std::size_t expected = v < (1u << 7)    ? 1
                                     : v < (1u << 14) ? 2
                                     : v < (1u << 21) ? 3
                                     : v < (1u << 28) ? 4
                                                      : 5;
        CHECK(b.size() == expected);
        std::uint32_t back = 0;
        std::string why;
        CHECK(readsVarint(b, back, why));
        CHECK(back == v);
    }
    std::vector<std::uint8_t> max;
    ByteWriter(max).varint(0xFFFFFFFFu);
    CHECK(max == std::vector<std::uint8_t>{0xFF, 0xFF, 0xFF, 0xFF, 0x0F});
}

TEST_CASE("mrmVarintRejectsOverlongValuesOf2To32AndNonMinimalEncodings") {
    std::uint32_t v;
    std::string why;
    CHECK_FALSE(readsVarint({0xFF, 0xFF, 0xFF, 0xFF, 0x10}, v, why)); // 2^32
    CHECK(why.find("2^32") != std::string::npos);
    CHECK_FALSE(readsVarint({0x80, 0x80, 0x80, 0x80, 0x80, 0x00}, v, why)); // six bytes
    CHECK(why.find("5 bytes") != std::string::npos);
    CHECK_FALSE(readsVarint({0x80, 0x00}, v, why)); // 0 in two bytes
    CHECK(why.find("non-minimal") != std::string::npos);
    CHECK_FALSE(readsVarint({0xFF, 0x80, 0x00}, v, why)); // 127 in three bytes
    CHECK_FALSE(readsVarint({0x81, 0x80, 0x80, 0x80, 0x00}, v, why));
    CHECK_FALSE(readsVarint({0x80}, v, why)); // cut off
    CHECK(why.find("past the end") != std::string::npos);
    CHECK_FALSE(readsVarint({}, v, why));
}

TEST_CASE("mrmSvarintZigzagMapsSmallMagnitudesToSmallCodes") {
    CHECK(zigzagEncode(0) == 0u);
    CHECK(zigzagEncode(-1) == 1u);
    CHECK(zigzagEncode(1) == 2u);
    CHECK(zigzagEncode(-2) == 3u);
    CHECK(zigzagEncode(std::numeric_limits<std::int32_t>::max()) == 0xFFFFFFFEu);
    CHECK(zigzagEncode(std::numeric_limits<std::int32_t>::min()) == 0xFFFFFFFFu);
    for (std::int32_t s : {0, 1, -1, 63, -64, 64, std::numeric_limits<std::int32_t>::min(),
                           std::numeric_limits<std::int32_t>::max()}) {
        CHECK(zigzagDecode(zigzagEncode(s)) == s);
        std::vector<std::uint8_t> b;
        ByteWriter(b).svarint(s);
        ByteReader r(b.data(), b.size());
        std::int32_t back = 0;
        CHECK(r.svarint(back));
        CHECK(back == s);
    }
}

TEST_CASE("mrmByteReaderFixedFieldsAreLittleEndianAndStopAtTheEnd") {
    const std::vector<std::uint8_t> b = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07};
    ByteReader r(b.data(), b.size());
    std::uint16_t a = 0;
    std::uint32_t c = 0;
    std::uint64_t d = 0;
    CHECK(r.u16(a));
    CHECK(a == 0x0201);
    CHECK(r.u32(c));
    CHECK(c == 0x06050403u);
    CHECK_FALSE(r.u64(d)); // one byte left
    CHECK(r.position() == 6);
    CHECK_FALSE(r.u32(c));
    std::uint8_t e = 0;
    CHECK(r.u8(e));
    CHECK(e == 0x07);
    CHECK(r.atEnd());
    std::vector<std::uint8_t> w;
    ByteWriter(w).f64(-0.0);
    CHECK(w == std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 0, 0x80});
}

TEST_CASE("mrmStatusCodeNameNamesEveryCode") {
    CHECK(std::string(statusCodeName(StatusCode::Ok)) == "Ok");
    CHECK(std::string(statusCodeName(StatusCode::Truncated)) == "Truncated");
    CHECK(std::string(statusCodeName(StatusCode::BadSignature)) == "BadSignature");
    CHECK(std::string(statusCodeName(StatusCode::UnsupportedVersion)) == "UnsupportedVersion");
    CHECK(std::string(statusCodeName(StatusCode::UnsupportedChunk)) == "UnsupportedChunk");
    CHECK(std::string(statusCodeName(StatusCode::ChecksumMismatch)) == "ChecksumMismatch");
    CHECK(std::string(statusCodeName(StatusCode::Invalid)) == "Invalid");
    CHECK(std::string(statusCodeName(StatusCode::LimitExceeded)) == "LimitExceeded");
    CHECK(std::string(statusCodeName(StatusCode::BadRequest)) == "BadRequest");
}

TEST_CASE("mrmFormatVersionConstantMatchesTheSpecVersionLine") {
    std::ifstream spec(std::string(MRMESH_SPEC_DIR) + "/FORMAT.md");
    REQUIRE(spec.good());
    std::string line;
    int found = -1;
    const std::regex versionLine(R"(^Format version: (\d+)\s*$)");
    while (std::getline(spec, line)) {
        std::smatch m;
        if (std::regex_match(line, m, versionLine)) {
            found = std::stoi(m[1]);
            break;
        }
    }
    CHECK(found == int(kFormatVersion));
}

TEST_CASE("writeMrmThenReadMrmRoundTripsEveryField") {
    MrmFile original = octahedronFile();
    std::vector<std::uint8_t> bytes;
    REQUIRE(writeMrm(original, bytes).ok());
    MrmFile back;
    Status s = readBytes(bytes, back);
    REQUIRE_MESSAGE(s.ok(), s.message);
    checkSameFile(original, back); // `original` now carries the fields the writer filled in
    CHECK(back.complete);
    CHECK(back.reachedCheckpoint == 5);
}

TEST_CASE("writeMrmFillsCountsEndOffsetsAndCumulativeCoefficients") {
    MrmFile f = octahedronFile();
    f.header.segmentCount = 99; // overwritten
    f.header.coefficientCount = 7;
    f.checkpoints[3].endOffset = 1;
    f.checkpoints[3].coefficients = 1;
    std::vector<std::uint8_t> bytes;
    REQUIRE(writeMrm(f, bytes).ok());
    CHECK(f.header.segmentCount == 5);
    CHECK(f.header.coefficientCount == 12);
    CHECK(f.header.baseVertexCount == 6);
    CHECK(f.header.baseFaceCount == 8);
    const std::uint64_t cumulative[] = {0, 4, 7, 10, 10, 12};
    for (int k = 0; k <= 5; ++k) CHECK(f.checkpoints[k].coefficients == cumulative[k]);

    const auto chunks = splitChunks(bytes);
    const auto ends = chunkEnds(bytes);
    const ChunkType order[] = {kHead, kName, kBase, kCkpt, kSegm, kSegm, kSegm, kSegm, kSegm, kMend};
    REQUIRE(chunks.size() == std::size(order));
    for (std::size_t i = 0; i < chunks.size(); ++i) CHECK(describe(chunks[i].type) == describe(order[i]));
    for (int k = 0; k <= 5; ++k) CHECK(f.checkpoints[k].endOffset == ends[3 + k]);
    CHECK(!chunks[4].payload.empty());
    CHECK(chunks[7].payload.empty()); // the empty segment is an empty string
    CHECK(std::string(chunks[1].payload.begin(), chunks[1].payload.end()) == "octahedron.obj");
}

TEST_CASE("writeMrmIsDeterministicAndOmitsAnEmptyName") {
    CHECK(writeOrFail(octahedronFile()) == writeOrFail(octahedronFile()));
    MrmFile unnamed = octahedronFile();
    unnamed.name.clear();
    const auto chunks = splitChunks(writeOrFail(unnamed));
    for (const auto& c : chunks) CHECK(c.type != kName);
    MrmFile back;
    REQUIRE(readBytes(writeOrFail(unnamed), back).ok());
    CHECK(back.name.empty());
}

TEST_CASE("writeMrmThenReadMrmRoundTripsAFileWithoutLevels") {
    MrmFile f = octahedronBaseOnly();
    std::vector<std::uint8_t> bytes;
    REQUIRE(writeMrm(f, bytes).ok());
    MrmFile back;
    REQUIRE(readBytes(bytes, back).ok());
    checkSameFile(f, back);
    CHECK(back.complete);
    CHECK(back.reachedCheckpoint == 0);
    f.header.wavelet = Wavelet::Lazy;
    REQUIRE(writeMrm(f, bytes).ok());
    REQUIRE(readBytes(bytes, back).ok());
    CHECK(back.header.wavelet == Wavelet::Lazy);
}

TEST_CASE("writeMrmRefusesInvalidInputWithInvalidAndLeavesFileAndOutputUntouched") {
    auto refuses = [](const std::function<void(MrmFile&)>& breakIt, const char* expectedWords) {
        MrmFile f = octahedronFile();
        breakIt(f);
        const MrmFile before = f;
        std::vector<std::uint8_t> out = {1, 2, 3};
        Status s = writeMrm(f, out);
        CHECK(s.code == StatusCode::Invalid);
        CHECK_MESSAGE(s.message.find(expectedWords) != std::string::npos, s.message);
        CHECK(out.empty());
        checkSameFile(before, f);
    };
    refuses([](MrmFile& f) { f.segments[0].edges = {0, 5, 3, 11}; }, "strictly increasing");
    refuses([](MrmFile& f) { f.segments[0].edges = {0, 3, 3, 11}; }, "strictly increasing");
    refuses([](MrmFile& f) { f.segments[1].values.pop_back(); }, "differ in size");
    refuses([](MrmFile& f) { f.checkpoints.pop_back(); }, "checkpoint");
    refuses([](MrmFile& f) { f.header.epsilon1 = std::nan(""); }, "not finite");
    refuses([](MrmFile& f) { f.header.boxMax[1] = INFINITY; }, "not finite");
    refuses([](MrmFile& f) { f.checkpoints[2].errorBound = NAN; }, "errorBound");
    refuses([](MrmFile& f) { f.header.levelStep.push_back(1); }, "levelStep");
    refuses([](MrmFile& f) { f.header.levelStep[1] = 0; }, "levelStep");
    refuses([](MrmFile& f) { f.header.baseStep = -1; }, "baseStep");
    refuses([](MrmFile& f) { f.header.boxMin[0] = 2; }, "boxMin");
    refuses([](MrmFile& f) { f.segments[1].edges[2] = 12; }, "not below E_j"); // E_0 = 12
    refuses([](MrmFile& f) { f.segments[4].edges[1] = 48; }, "not below E_j"); // E_1 = 48
    refuses([](MrmFile& f) { f.segments[1].edges = {1, 3, 7}; }, "in two segments");
    refuses([](MrmFile& f) { f.segments[4].edges = {10, 20}; }, "in two segments");
    refuses(
        [](MrmFile& f) {
            f.segments[4].level = 0, f.checkpoints[5].level = 0;
            f.segments[4].edges = {4, 6};
        },
        "level decreases");
    refuses([](MrmFile& f) { f.checkpoints[2].level = 1; }, "level differs");
    refuses([](MrmFile& f) { f.checkpoints[0].faces = 9; }, "checkpoint 0");
    refuses([](MrmFile& f) { f.segments[0].level = 2; }, "not below J");
    refuses([](MrmFile& f) { f.header.levels = 3, f.header.levelStep.push_back(0.001); },
            "no segment of level 2");
    refuses([](MrmFile& f) { f.base.faces[0] = {0, 4, 2}; }, "base complex"); // flipped face
    refuses([](MrmFile& f) { f.base.faces[0] = {0, 0, 4}; }, "repeats a corner");
    refuses([](MrmFile& f) { f.base.positions.push_back({0, 0, 0}); }, "on no face");
    refuses([](MrmFile& f) { std::swap(f.base.faces[0], f.base.faces[1]); }, "coded order");
    refuses(
        [](MrmFile& f) {
            f.base.faces[0] = {f.base.faces[0][1], f.base.faces[0][2], f.base.faces[0][0]};
        },
        "coded order");
    refuses([](MrmFile& f) { f.checkpoints[3].errorBound = 1e39; }, "binary32");
    refuses([](MrmFile& f) { f.header.boxMax[2] = 1e39; }, "binary32");
    refuses([](MrmFile& f) { f.checkpoints[2].faces = 19; }, "decrease");
    refuses([](MrmFile& f) { f.name = std::string(1025, 'a'); }, "1024");
    refuses([](MrmFile& f) { f.name = "bad\xC0\xAF"; }, "UTF-8");
    refuses([](MrmFile& f) { f.header.wavelet = Wavelet(2); }, "wavelet");
}

TEST_CASE("writeMrmRoundsBinary32FieldsSoThatBoundsNeverShrinkAndTheBoxStillContains") {
    MrmFile f = octahedronFile();
    const double bound = 0.1 + 1e-12, lo = -1.0 - 1e-9, hi = 1.0 / 3.0, eps = 0.001;
    f.checkpoints[4].errorBound = bound;
    f.header.boxMin[0] = lo;
    f.header.boxMax[0] = hi;
    f.header.epsilon1 = eps;
    std::vector<std::uint8_t> bytes;
    REQUIRE(writeMrm(f, bytes).ok());
    MrmFile back;
    REQUIRE(readBytes(bytes, back).ok());
    checkSameFile(f, back); // the writer reports what it stored
    CHECK(back.checkpoints[4].errorBound >= bound);
    CHECK(double(float(back.checkpoints[4].errorBound)) == back.checkpoints[4].errorBound);
    CHECK(back.checkpoints[4].errorBound - bound < 1e-7 * bound);
    CHECK(back.header.boxMin[0] <= lo);
    CHECK(back.header.boxMax[0] >= hi);
    CHECK(back.header.epsilon1 >= eps);
    CHECK(std::nextafter(float(back.header.epsilon1), 0.0f) < eps); // the nearest float above, not further
}

TEST_CASE("writeMrmStoresALevelStepEqualToBaseStepInOneByte") {
    MrmFile f = octahedronFile();
    f.header.levelStep = {f.header.baseStep, 0.25};
    const auto bytes = writeOrFail(f);
    const auto head = splitChunks(bytes)[0].payload;
    REQUIRE(head.size() == 87 - 8);
    CHECK(head[kHeadFlag0] == 0);
    CHECK(head[kHeadFlag0 + 1] == 1);
    MrmFile back;
    REQUIRE(readBytes(bytes, back).ok());
    CHECK(bits(back.header.levelStep) == bits(std::vector<double>{f.header.baseStep, 0.25}));
}

TEST_CASE("readMrmSkipsUnknownAncillaryChunksWhereverTheyAppear") {
    MrmFile expected;
    REQUIRE(readBytes(writeOrFail(octahedronFile()), expected).ok());
    const auto chunks = splitChunks(writeOrFail(octahedronFile()));
    for (std::size_t at = 1; at < chunks.size(); ++at) { // after HEAD … before MEND
        CAPTURE(at);
        auto edited = chunks;
        edited.insert(edited.begin() + std::ptrdiff_t(at), RawChunk{{'z', 'z', 'T', 'x'}, {1, 2, 3, 4, 5}});
        edited.insert(edited.begin() + std::ptrdiff_t(at), RawChunk{{'e', 'm', 'p', 't'}, {}});
        MrmFile back;
        Status s = readBytes(joinChunks(edited), back);
        REQUIRE_MESSAGE(s.ok(), s.message);
        CHECK(back.complete);
        checkSameFile(back, [&] {
            MrmFile e = expected; // only the offsets moved
            e.checkpoints = back.checkpoints;
            return e;
        }());
    }
}

TEST_CASE("readMrmRejectsAncillaryChunkBeforeHeadOrAnythingAfterMend") {
    auto chunks = splitChunks(writeOrFail(octahedronFile()));
    auto before = chunks;
    before.insert(before.begin(), RawChunk{{'a', 'b', 'c', 'd'}, {}});
    CHECK(readCode(joinChunks(before)) == StatusCode::Invalid);
    auto after = chunks;
    after.push_back(RawChunk{{'a', 'b', 'c', 'd'}, {}});
    CHECK(readCode(joinChunks(after)) == StatusCode::Invalid);
    auto bytes = writeOrFail(octahedronFile());
    bytes.push_back(0);
    CHECK(readCode(bytes) == StatusCode::Invalid);
}

TEST_CASE("readMrmRejectsUnknownCriticalChunkAsUnsupported") {
    const auto chunks = splitChunks(writeOrFail(octahedronFile()));
    for (std::size_t at : {1u, 3u, 5u, 9u}) {
        auto edited = chunks;
        edited.insert(edited.begin() + at, RawChunk{{'X', 'T', 'R', 'A'}, {9, 9}});
        MrmFile out;
        Status s = readBytes(joinChunks(edited), out);
        CHECK(s.code == StatusCode::UnsupportedChunk);
        CHECK(s.message.find("XTRA") != std::string::npos);
    }
    auto edited = chunks;
    edited.insert(edited.begin() + 1, RawChunk{{'X', 'T', '1', 'A'}, {}}); // not letters
    CHECK(readCode(joinChunks(edited)) == StatusCode::Invalid);
}

TEST_CASE("readMrmRejectsVersions0And1And3AsUnsupportedAndAForeignSignature") {
    const auto chunks = splitChunks(writeOrFail(octahedronFile()));
    CHECK(readCode(joinChunks(chunks, true, 2)) == StatusCode::Ok);
    CHECK(readCode(joinChunks(chunks, true, 1)) == StatusCode::UnsupportedVersion); // the pre-release format
    CHECK(readCode(joinChunks(chunks, true, 3)) == StatusCode::UnsupportedVersion);
    CHECK(readCode(joinChunks(chunks, true, 0)) == StatusCode::UnsupportedVersion);
    CHECK(readCode(joinChunks(chunks, true, 0xFFFFFFFFu)) == StatusCode::UnsupportedVersion);
    auto bytes = writeOrFail(octahedronFile());
    bytes[1] = 'X';
    CHECK(readCode(bytes) == StatusCode::BadSignature);
    CHECK(readCode({'P', 'K'}) == StatusCode::BadSignature);
    CHECK(readCode({}) == StatusCode::Truncated);
    MrmFile out;
    CHECK(readMrm(nullptr, 0, out).code == StatusCode::Truncated);
}

TEST_CASE("readMrmRejectsCriticalChunksMissingRepeatedOrOutOfOrder") {
    const auto chunks = splitChunks(writeOrFail(octahedronFile())); // HEAD name BASE CKPT SEGM×5 MEND
    auto swapped = chunks;
    std::swap(swapped[0], swapped[2]);
    CHECK(readCode(joinChunks(swapped)) == StatusCode::Invalid);
    auto noBase = chunks;
    noBase.erase(noBase.begin() + 2);
    CHECK(readCode(joinChunks(noBase)) == StatusCode::Invalid);
    auto twoHeads = chunks;
    twoHeads.insert(twoHeads.begin() + 1, chunks[0]);
    CHECK(readCode(joinChunks(twoHeads)) == StatusCode::Invalid);
    auto missingSegment = chunks; // MEND where segment 5 must come
    missingSegment.erase(missingSegment.begin() + 8);
    CHECK(readCode(joinChunks(missingSegment, false)) == StatusCode::Invalid);
    auto extraSegment = chunks;
    extraSegment.insert(extraSegment.begin() + 9, chunks[7]);
    CHECK(readCode(joinChunks(extraSegment)) == StatusCode::Invalid);
    auto twoNames = chunks;
    twoNames.insert(twoNames.begin() + 2, chunks[1]);
    CHECK(readCode(joinChunks(twoNames)) == StatusCode::Invalid);
    auto mendPayload = chunks;
    mendPayload.back().payload = {0};
    CHECK(readCode(joinChunks(mendPayload)) == StatusCode::Invalid);
}

TEST_CASE("readMrmRejectsHeadFieldsOutsideTheirRanges") {
    CHECK(readCode(withChunk(kHead, 0, [](auto&) {})) == StatusCode::Ok);
    CHECK(readCode(withChunk(kHead, 0, [](auto& p) { p[0] = 2; })) == StatusCode::Invalid);  // wavelet
    CHECK(readCode(withChunk(kHead, 0, [](auto& p) { p[1] = 16; })) == StatusCode::Invalid); // J > 15
    CHECK(readCode(withChunk(kHead, 0, [](auto& p) { p[1] = 3; })) == StatusCode::Invalid);  // a third step
    CHECK(readCode(withChunk(kHead, 0, [](auto& p) { p.push_back(0); })) == StatusCode::Invalid);
    CHECK(readCode(withChunk(kHead, 0, [](auto& p) { p.pop_back(); })) == StatusCode::Invalid);
    CHECK(readCode(withHeadVarint(2, 2)) == StatusCode::Invalid); // m < 3
    CHECK(readCode(withHeadVarint(2, (1u << 24) + 1)) == StatusCode::Invalid);
    CHECK(readCode(withHeadVarint(3, 0)) == StatusCode::Invalid); // r
    CHECK(readCode(withHeadVarint(3, (1u << 24) + 1)) == StatusCode::Invalid);
    CHECK(readCode(withHeadVarint(4, 1)) == StatusCode::Invalid); // S < J
    CHECK(readCode(withHeadVarint(4, (1u << 16) + 1)) == StatusCode::Invalid);
    CHECK(readCode(withChunk(kHead, 0, [](auto& p) { p[2] = 0x86; })) ==
          StatusCode::Invalid);                                                      // varint runs on
    CHECK(readCode(withHeadF32(kHeadBoxMin, 1.5f)) == StatusCode::Invalid);          // boxMin.x > boxMax.x
    CHECK(readCode(withHeadF32(kHeadBoxMax + 4, NAN)) == StatusCode::Invalid);       // boxMax.y
    CHECK(readCode(withHeadF32(kHeadEpsilon1, -1e-9f)) == StatusCode::Invalid);      // epsilon1
    CHECK(readCode(withHeadF32(kHeadEpsilon2, INFINITY)) == StatusCode::Invalid);    // epsilon2
    CHECK(readCode(withHeadF64(kHeadOrigin + 8, -INFINITY)) == StatusCode::Invalid); // origin.y
    CHECK(readCode(withHeadF64(kHeadBaseStep, 0.0)) == StatusCode::Invalid);         // baseStep
    CHECK(readCode(withHeadF64(kHeadStep1, -0.5)) == StatusCode::Invalid);           // levelStep[1]
    CHECK(readCode(withHeadF64(kHeadStep0, NAN)) == StatusCode::Invalid);            // levelStep[0]
    CHECK(readCode(withChunk(kHead, 0, [](auto& p) { p[kHeadFlag0] = 2; })) == StatusCode::Invalid);
    // Flag 0 with the f64 still there: its first byte is read as level 1's flag.
    CHECK(readCode(withChunk(kHead, 0, [](auto& p) { p[kHeadFlag0] = 0; })) == StatusCode::Invalid);
    // Informative fields may hold anything valid.
    CHECK(readCode(withHeadF32(kHeadEpsilon2, 0.0f)) == StatusCode::Ok);
}

TEST_CASE("readMrmDerivesComponentAndCoefficientCountsThatHeadNoLongerStores") {
    MrmFile back;
    REQUIRE(readBytes(writeOrFail(octahedronFile()), back).ok());
    CHECK(back.header.componentCount == 1);
    CHECK(back.header.coefficientCount == 12);
}

TEST_CASE("readMrmRejectsBaseThatIsNotTheCodeOfAComplexWithTheHeadersCounts") {
    const auto chunks = splitChunks(writeOrFail(octahedronFile()));
    const std::vector<std::uint8_t> code = chunks[2].payload;
    auto withBase = [&](std::vector<std::uint8_t> payload) {
        return withChunk(kBase, 0, [&](auto& p) { p = payload; });
    };
    CHECK(readCode(withBase(code)) == StatusCode::Ok);
    // Five more bytes are past the four that the decoder may read beyond the code (§14.3).
    auto longer = code;
    longer.insert(longer.end(), {0x5A, 0x5A, 0x5A, 0x5A, 0x5A});
    CHECK(readCode(withBase(longer)) == StatusCode::Invalid);
    CHECK(readCode(withBase(std::vector<std::uint8_t>(
              code.begin(), code.begin() + std::ptrdiff_t(code.size() / 2)))) == StatusCode::Invalid);
    CHECK(readCode(withBase({})) == StatusCode::Invalid);
    CHECK(readCode(withBase({0xFF, 0xFF, 0xFF, 0xFF, 0x12})) == StatusCode::Invalid);
    CHECK(readCode(withBase({1, 2, 3})) == StatusCode::Invalid);
    // A valid code of another complex: a tetrahedron where HEAD says 6 vertices and 8 faces.
    BaseComplexChunk tetra;
    tetra.faces = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
    tetra.positions = {{0, 0, 0}, {100, 0, 0}, {0, 100, 0}, {0, 0, 100}};
    std::vector<std::uint8_t> tetraCode;
    BaseComplexOrder order;
    REQUIRE(encodeBaseComplex(tetra, tetraCode, order).ok());
    MrmFile out;
    const Status s = readBytes(withBase(tetraCode), out);
    CHECK(s.code == StatusCode::Invalid);
    CHECK(s.message.find("BASE") != std::string::npos);
}

TEST_CASE("readMrmRejectsCheckpointTableThatDisagreesWithTheSegments") {
    CHECK(readCode(withCheckpoints([](auto&) {})) == StatusCode::Ok);
    CHECK(readCode(withCheckpoints([](auto& c) { c[0].errorBound = -1; })) == StatusCode::Invalid);
    CHECK(readCode(withCheckpoints([](auto& c) { c[4].errorBound = NAN; })) == StatusCode::Invalid);
    CHECK(readCode(withCheckpoints([](auto& c) { c[4].errorBound = INFINITY; })) == StatusCode::Invalid);
    CHECK(readCode(withCheckpoints([](auto& c) { c[2].segmentBytes -= 1; })) == StatusCode::Invalid);
    CHECK(readCode(withCheckpoints([](auto& c) { c[5].segmentBytes += 1; })) == StatusCode::Invalid);
    CHECK(readCode(withCheckpoints([](auto& c) { c[4].segmentBytes = 8; })) == StatusCode::Invalid); // < 9
    CHECK(readCode(withCheckpoints([](auto& c) { c[1].count = 13; })) == StatusCode::Invalid);       // > E_0
    CHECK(readCode(withCheckpoints([](auto& c) { c[2].count = 0; })) ==
          StatusCode::Invalid); // data, no count
    CHECK(readCode(withCheckpoints([](auto& c) { c[5].levelIncrease = 1; })) ==
          StatusCode::Invalid); // level 2
    CHECK(readCode(withCheckpoints([](auto& c) {
              c[1].levelIncrease = 1; // levels 1, 1, 1, 1, 1: none of level 0
              c[3].levelIncrease = 0;
          })) == StatusCode::Invalid);
    CHECK(readCode(withCheckpoints([](auto& c) { c[1].facesIncrease = ~std::uint64_t(0) - 3; })) ==
          StatusCode::Invalid); // faces past 2^64
    CHECK(readCode(withCheckpoints([](auto& c) { c.pop_back(); })) == StatusCode::Invalid);
    CHECK(readCode(withChunk(
              kCkpt, 0, [](auto& p) { p.push_back(0); }, false)) == StatusCode::Invalid);
    CHECK(readCode(withChunk(
              kCkpt, 0, [](auto& p) { p.pop_back(); }, false)) == StatusCode::Invalid);
    // Faces and vertices are what the encoder measured; the reader cannot check them.
    CHECK(readCode(withCheckpoints([](auto& c) { c[3].facesIncrease += 5; })) == StatusCode::Ok);
}

TEST_CASE("readMrmReadsTheCheckpointTableAsTheWriterFilledIt") {
    MrmFile f = octahedronFile();
    const auto bytes = writeOrFail(f);
    MrmFile written = f;
    std::vector<std::uint8_t> again;
    REQUIRE(writeMrm(written, again).ok());
    MrmFile back;
    REQUIRE(readBytes(bytes, back).ok());
    const auto ends = chunkEnds(bytes);
    for (int k = 0; k <= 5; ++k) {
        CAPTURE(k);
        CHECK(back.checkpoints[k].endOffset == ends[3 + k]);
        CHECK(back.checkpoints[k].faces == written.checkpoints[k].faces);
        CHECK(back.checkpoints[k].vertices == written.checkpoints[k].vertices);
    }
}

TEST_CASE("readMrmRejectsSegmentsThatBreakTheSegmentRules") {
    auto segm = [](std::size_t nth, std::vector<std::uint8_t> payload) {
        return withChunk(kSegm, nth, [&](auto& p) { p = payload; });
    };
    // The fixture's own segment 2, rebuilt by the test: accepted.
    CHECK(readCode(segm(1, segmentPayload({1, 2, 7}, {{0, 0, -1}, {12345, 0, 0}, {3, 3, 3}}))) ==
          StatusCode::Ok);
    MrmFile out;
    Status s = readBytes(segm(1, segmentPayload({1, 3, 7}, {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}})), out);
    CHECK(s.code == StatusCode::Invalid); // edge 3 is also in segment 1
    CHECK(s.message.find("two segments") != std::string::npos);
    CHECK(readCode(segm(4, segmentPayload({10, 20}, {{1, 0, 0}, {0, 1, 0}}))) == StatusCode::Invalid);
    s = readBytes(segm(1, segmentPayload({1, 2, 12}, {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}})), out);
    CHECK(s.code == StatusCode::Invalid); // 12 = E_0
    CHECK(s.message.find("E_j") != std::string::npos);
    CHECK(readCode(segm(4, segmentPayload({5, 48}, {{1, 0, 0}, {0, 1, 0}}))) == StatusCode::Invalid); // E_1
    CHECK(readCode(segm(3, {0x28})) == StatusCode::Invalid); // count 0 with data
    CHECK(readCode(segm(1, {0xFF, 0xFF, 0xFF, 0xFF, 0, 0})) == StatusCode::Invalid);
    // A string of many large coefficients read as the table's three: bytes follow the third.
    std::vector<std::uint32_t> manyEdges;
    std::vector<QuantizedVec> manyValues;
    for (std::uint32_t e = 0; e < 40; ++e)
        manyEdges.push_back(e), manyValues.push_back({1 << 20, -(1 << 19), 77777});
    s = readBytes(segm(1, segmentPayload(manyEdges, manyValues)), out);
    CHECK(s.code == StatusCode::Invalid);
    CHECK_MESSAGE(s.message.find("follow") != std::string::npos, s.message);
    // The three coefficients of segment 2 read as 12 (the table edited to match): cut short.
    auto chunks = splitChunks(writeOrFail(octahedronFile()));
    std::vector<CheckpointRecord> records;
    REQUIRE(parseCheckpointTable(chunks[3].payload, records));
    records[5].count = 12;
    chunks[3].payload = checkpointTable(records);
    chunks[8].payload =
        segmentPayload({5, 20}, {{1 << 20, -(1 << 20), 1 << 20}, {-(1 << 20), 1 << 20, 99999}});
    s = readBytes(joinChunks(chunks), out);
    CHECK(s.code == StatusCode::Invalid);
    CHECK_MESSAGE(s.message.find("cut short") != std::string::npos, s.message);
}

TEST_CASE("mrmCoefficientCodeRoundTripsExtremesAndGapsOfEverySize") {
    Segment seg;
    std::mt19937 rng(7);
    std::uint32_t edge = 0;
    for (int i = 0; i < 500; ++i) {
        edge += 1 + (i % 50 == 0 ? (1u << (i % 31)) : rng() % 5);
        seg.edges.push_back(edge);
        const std::int32_t pick[] = {0, 1, -1, INT32_MIN, INT32_MAX, std::int32_t(rng()), -3, 100};
        seg.values.push_back({pick[rng() % 8], pick[rng() % 8], pick[rng() % 8]});
    }
    std::vector<std::uint8_t> code;
    encodeSegment(seg, code);
    Segment back;
    const Status s = decodeSegment(code.data(), code.size(), 500, std::uint64_t(edge) + 1, back);
    REQUIRE_MESSAGE(s.ok(), s.message);
    CHECK(back.edges == seg.edges);
    CHECK(back.values == seg.values);
    CHECK(decodeSegment(code.data(), code.size(), 500, edge, back).code ==
          StatusCode::Invalid); // last edge = E
    Segment empty;
    encodeSegment(empty, code);
    CHECK(code.empty());
    CHECK(decodeSegment(code.data(), 0, 0, 10, back).ok());
}

TEST_CASE("readMrmRefusesASegmentOfALevelBeyondTheFaceLimitOnlyWhenReached") {
    const auto bytes = writeOrFail(octahedronFile());
    ReadOptions tight;
    tight.maxFaces = 10; // 3·10 ≥ E_0 = 12, < E_1 = 48
    MrmFile out;
    CHECK(readBytes(bytes, out, tight).code == StatusCode::LimitExceeded);
    const auto ends = chunkEnds(bytes);
    const std::vector<std::uint8_t> levelZeroOnly(bytes.begin(), bytes.begin() + std::ptrdiff_t(ends[5] + 3));
    Status s = readBytes(levelZeroOnly, out, tight);
    REQUIRE_MESSAGE(s.ok(), s.message);
    CHECK(out.reachedCheckpoint == 2);
    CHECK_FALSE(out.complete);
}

TEST_CASE("readMrmReportsChecksumMismatchWithChunkTypeAndOffset") {
    auto bytes = writeOrFail(octahedronFile());
    const auto ends = chunkEnds(bytes);
    bytes[ends[2] + 5] ^= 0x01; // first payload byte of CKPT (type and a one-byte length before it)
    MrmFile out;
    Status s = readBytes(bytes, out);
    CHECK(s.code == StatusCode::ChecksumMismatch);
    CHECK(s.message.find("CKPT") != std::string::npos);
    CHECK(s.message.find(std::to_string(ends[2])) != std::string::npos);
    CHECK(out.checkpoints.empty()); // reset on failure
}

TEST_CASE("readMrmRejectsANameThatIsTooLongOrNotUtf8") {
    CHECK(readCode(withChunk(kName, 0, [](auto& p) { p.assign(1025, 'n'); })) == StatusCode::Invalid);
    CHECK(readCode(withChunk(kName, 0, [](auto& p) { p.assign(1024, 'n'); })) == StatusCode::Ok);
    CHECK(readCode(withChunk(kName, 0, [](auto& p) { p = {'a', 0xED, 0xA0, 0x80}; })) == StatusCode::Invalid);
    CHECK(readCode(withChunk(kName, 0, [](auto& p) { p = {0xE2, 0x82, 0xAC}; })) == StatusCode::Ok); // €
    CHECK(readCode(withChunk(kName, 0, [](auto& p) { p.clear(); })) == StatusCode::Ok);
}

TEST_CASE("mrmFindRepeatedEdgeFindsAnEdgeInTwoSegmentsWithBitmapAndWithSort") {
    auto segments = [](std::vector<std::vector<std::uint32_t>> lists) {
        Vector<Segment> s;
        for (auto& l : lists) {
            Segment seg;
            seg.edges.assign(l.begin(), l.end());
            seg.values.resize(l.size());
            s.push_back(seg);
        }
        return s;
    };
    const auto disjoint = segments({{0, 4, 9}, {1, 2, 3}, {5, 10}});
    const auto repeated = segments({{0, 4, 9}, {1, 2, 3}, {4, 10}});
    for (std::uint64_t edgeCount : {std::uint64_t(11), std::uint64_t(1) << 40}) { // bitmap, sorted copy
        CAPTURE(edgeCount);
        CHECK_FALSE(findRepeatedEdge(disjoint, 0, 3, edgeCount).has_value());
        REQUIRE(findRepeatedEdge(repeated, 0, 3, edgeCount).has_value());
        CHECK(*findRepeatedEdge(repeated, 0, 3, edgeCount) == 4u);
        CHECK_FALSE(findRepeatedEdge(repeated, 1, 3, edgeCount).has_value()); // only within the range
    }
}
