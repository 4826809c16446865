// The reader on damaged and hostile input: every prefix, every flipped byte, mutations behind
// valid checksums, random garbage and counts that would ask for huge buffers. Each call must
// return a status (never crash, hang or trip a sanitizer), and the status must be the one
// spec §3/§6/§13 imply.
//
// Byte flips: a flip inside a chunk's type, payload or CRC is a ChecksumMismatch (the CRC
// covers type and payload and is checked first). A flip in a length field moves the chunk's
// end: if that end is still inside the data, the CRC is read from the wrong place and
// mismatches; if it runs past the data, the file looks like a prefix. Before CKPT a prefix is
// Truncated. After CKPT the table fixes where every SEGM chunk ends, so a header whose
// extent disagrees is Invalid even with its payload cut off, and MEND must be empty. Hence
// no single flipped byte of a whole file reads as Ok.
#include "format/ByteIO.h"
#include "format/ChunkLayout.h"
#include "format/MrmReader.h"
#include "support/MrmFixtures.h"

#include <doctest/doctest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>

using namespace mrmesh::format;
using namespace mrmesh::test;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// Caps the address space at its current size plus a small budget, so an allocation the input
// does not justify fails (the reader reports LimitExceeded) instead of quietly succeeding.
// AddressSanitizer reserves terabytes of shadow memory up front, so there the cap is off and
// only the status and the time are checked.
class AddressSpaceBudget {
  public:
    explicit AddressSpaceBudget(std::uint64_t budgetBytes) {
        if (kAddressSanitizer || getrlimit(RLIMIT_AS, &saved_) != 0) return;
        std::ifstream statm("/proc/self/statm");
        std::uint64_t pages = 0;
        if (!(statm >> pages)) return;
        rlimit capped = saved_;
        capped.rlim_cur = pages * std::uint64_t(sysconf(_SC_PAGESIZE)) + budgetBytes;
        if (saved_.rlim_max != RLIM_INFINITY && capped.rlim_cur > saved_.rlim_max) return;
        active_ = setrlimit(RLIMIT_AS, &capped) == 0;
    }
    ~AddressSpaceBudget() {
        if (active_) setrlimit(RLIMIT_AS, &saved_);
    }
    AddressSpaceBudget(const AddressSpaceBudget&) = delete;
    AddressSpaceBudget& operator=(const AddressSpaceBudget&) = delete;

  private:
    rlimit saved_{};
    bool active_ = false;
};

struct TimedRead {
    Status status;
    double seconds = 0;
};

TimedRead readWithinBudget(const std::vector<std::uint8_t>& bytes) {
    MrmFile out;
    TimedRead r;
    const auto start = std::chrono::steady_clock::now();
    {
        AddressSpaceBudget budget(64ull << 20);
        r.status = readMrm(bytes.data(), bytes.size(), out);
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

// What an Ok reading must satisfy whatever the input was.
void checkConsistent(const MrmFile& f) {
    REQUIRE(f.base.faces.size() == f.header.baseFaceCount);
    REQUIRE(f.base.positions.size() == f.header.baseVertexCount);
    for (const auto& face : f.base.faces)
        for (auto c : face) REQUIRE(c < f.header.baseVertexCount);
    REQUIRE(f.checkpoints.size() == std::size_t(f.header.segmentCount) + 1);
    REQUIRE(f.segments.size() == f.reachedCheckpoint);
    REQUIRE(f.reachedCheckpoint <= f.header.segmentCount);
    for (std::size_t i = 0; i < f.segments.size(); ++i) {
        const Segment& s = f.segments[i];
        REQUIRE(s.level < f.header.levels);
        REQUIRE(s.level == f.checkpoints[i + 1].level);
        REQUIRE(s.edges.size() == s.values.size());
        for (std::size_t e = 1; e < s.edges.size(); ++e) REQUIRE(s.edges[e - 1] < s.edges[e]);
    }
}

StatusCode readCode(const std::vector<std::uint8_t>& bytes) {
    MrmFile out;
    Status s = readMrm(bytes.data(), bytes.size(), out);
    if (s.ok()) checkConsistent(out);
    return s.code;
}

} // namespace

TEST_CASE("readMrmOfEveryPrefixReachesTheLastWholeCheckpointOrIsTruncated") {
    const auto bytes = writeOrFail(octahedronFile());
    MrmFile full;
    REQUIRE(readMrm(bytes.data(), bytes.size(), full).ok());
    for (std::size_t len = 0; len < bytes.size(); ++len) {
        CAPTURE(len);
        MrmFile out;
        Status s = readMrm(bytes.data(), len, out);
        if (len < full.checkpoints[0].endOffset) {
            CHECK(s.code == StatusCode::Truncated);
            continue;
        }
        REQUIRE_MESSAGE(s.ok(), s.message);
        std::uint32_t expected = 0;
        for (std::uint32_t k = 0; k < full.checkpoints.size(); ++k)
            if (full.checkpoints[k].endOffset <= len) expected = k;
        CHECK(out.reachedCheckpoint == expected);
        CHECK_FALSE(out.complete);
        REQUIRE(out.segments.size() == expected);
        for (std::uint32_t i = 0; i < expected; ++i) {
            CHECK(out.segments[i].edges == full.segments[i].edges);
            CHECK(out.segments[i].values == full.segments[i].values);
        }
        CHECK(out.base.faces == full.base.faces);
        CHECK(out.name == full.name);
        CHECK(out.checkpoints.size() == full.checkpoints.size());
    }
    MrmFile out;
    CHECK(readMrm(bytes.data(), bytes.size(), out).ok());
    CHECK(out.complete);
}

TEST_CASE("readMrmRejectsEveryFlippedByteOfAWholeFile") {
    const auto bytes = writeOrFail(octahedronFile());
    const auto ends = chunkEnds(bytes);
    std::vector<int> role(bytes.size(), 0); // 0 preamble, 1 type/payload/crc, 2 length
    for (std::size_t i = 0, start = kPreambleSize; i < ends.size(); start = ends[i++]) {
        for (std::size_t b = start; b < ends[i]; ++b) role[b] = 1;
        for (std::size_t b = start + 4; b < start + 8; ++b) role[b] = 2;
    }
    for (std::size_t i = 0; i < bytes.size(); ++i)
        for (std::uint8_t mask : {0x01, 0x20, 0x80, 0xFF}) {
            CAPTURE(i);
            CAPTURE(int(mask));
            auto damaged = bytes;
            damaged[i] ^= mask;
            const StatusCode code = readCode(damaged);
            CHECK(code != StatusCode::Ok);
            if (i < 8)
                CHECK(code == StatusCode::BadSignature);
            else if (i < kPreambleSize)
                CHECK(code == StatusCode::UnsupportedVersion);
            else if (role[i] == 1)
                CHECK(code == StatusCode::ChecksumMismatch);
        }
}

TEST_CASE("readMrmRejectsFlippedPayloadByteWithChecksumError") {
    const auto bytes = writeOrFail(octahedronFile());
    const auto chunks = splitChunks(bytes);
    const auto ends = chunkEnds(bytes);
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        const std::size_t start = ends[c] - kChunkOverhead - chunks[c].payload.size();
        for (std::size_t b = start + 8; b < ends[c] - 4; ++b) {
            auto damaged = bytes;
            damaged[b] ^= 0x04;
            MrmFile out;
            Status s = readMrm(damaged.data(), damaged.size(), out);
            CHECK(s.code == StatusCode::ChecksumMismatch);
            CHECK(s.message.find(describe(chunks[c].type)) != std::string::npos);
            CHECK(s.message.find("offset " + std::to_string(start)) != std::string::npos);
        }
    }
}

TEST_CASE("readMrmRejectsACutSegmentWhoseLengthDisagreesWithTheCheckpointTable") {
    const auto bytes = writeOrFail(octahedronFile());
    const auto ends = chunkEnds(bytes); // HEAD name BASE CKPT SEGM…
    std::vector<std::uint8_t> prefix(bytes.begin(), bytes.begin() + std::ptrdiff_t(ends[5] + 10));
    CHECK(readCode(prefix) == StatusCode::Ok); // a real prefix, reaching checkpoint 2
    prefix[ends[5] + 4] ^= 0x01;               // segment 3's length: its payload is still cut off
    CHECK(readCode(prefix) == StatusCode::Invalid);
    std::vector<std::uint8_t> withoutMend(bytes.begin(), bytes.begin() + std::ptrdiff_t(ends[8] + 8));
    CHECK(readCode(withoutMend) == StatusCode::Ok);
    withoutMend[ends[8] + 4] = 1; // MEND claiming a payload
    CHECK(readCode(withoutMend) == StatusCode::Invalid);
    std::vector<std::uint8_t> ancillary(bytes.begin(), bytes.begin() + std::ptrdiff_t(ends[4]));
    const std::uint8_t header[8] = {'j', 'u', 'n', 'k', 0xFF, 0xFF, 0, 0}; // would overlap segment 2
    ancillary.insert(ancillary.end(), header, header + 8);
    CHECK(readCode(ancillary) == StatusCode::Invalid);
}

TEST_CASE("readMrmSurvivesMutationsBehindValidChecksums") {
    const auto chunks = splitChunks(writeOrFail(octahedronFile()));
    int okCount = 0, total = 0;
    auto tally = [&](const std::vector<RawChunk>& edited, bool fixOffsets) {
        ++total;
        if (readCode(joinChunks(edited, fixOffsets)) == StatusCode::Ok) ++okCount;
    };
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        const bool compressed =
            chunks[c].type == kBase || (chunks[c].type == kSegm && chunks[c].payload.size() > 5);
        const std::size_t prefix = chunks[c].type == kSegm ? kSegmentFixedSize : 0;
        std::vector<std::uint8_t> raw = chunks[c].payload;
        if (compressed)
            raw = zstdContent(std::vector<std::uint8_t>(chunks[c].payload.begin() + std::ptrdiff_t(prefix),
                                                        chunks[c].payload.end()));
        for (std::size_t b = 0; b < raw.size(); ++b)
            for (std::uint8_t mask : {0x01, 0x02, 0x40, 0x80, 0xFF}) {
                CAPTURE(describe(chunks[c].type));
                CAPTURE(b);
                auto mutated = raw;
                mutated[b] ^= mask;
                auto edited = chunks;
                if (compressed) {
                    auto frame = zstdFrame(mutated);
                    edited[c].payload.resize(prefix);
                    edited[c].payload.insert(edited[c].payload.end(), frame.begin(), frame.end());
                } else {
                    edited[c].payload = mutated;
                }
                // Sizes of HEAD/CKPT/SEGM headers are unchanged, so offsets are left as read,
                // except where recompression moved them.
                tally(edited, compressed);
            }
    }
    MESSAGE(okCount << " of " << total << " checksum-valid mutations still read as Ok");
    CHECK(okCount < total);
}

TEST_CASE("readMrmOfRandomDamageNeverMisbehaves") {
    const auto bytes = writeOrFail(octahedronFile());
    std::mt19937 rng(20261212);
    for (int trial = 0; trial < 3000; ++trial) {
        auto damaged = bytes;
        const int flips = 1 + int(rng() % 8);
        for (int f = 0; f < flips; ++f) damaged[rng() % damaged.size()] = std::uint8_t(rng());
        if (rng() % 3 == 0) damaged.resize(rng() % damaged.size());
        if (rng() % 4 == 0) // sometimes keep the preamble intact so the chunk code runs
            std::copy(bytes.begin(), bytes.begin() + kPreambleSize, damaged.begin());
        readCode(damaged);
    }
    std::vector<std::uint8_t> garbage(bytes.begin(), bytes.begin() + kPreambleSize);
    for (int i = 0; i < 4096; ++i) garbage.push_back(std::uint8_t(rng()));
    CHECK(readCode(garbage) != StatusCode::Ok);
}

TEST_CASE("readMrmFailsFastOnHostileBaseCountsWithoutLargeAllocations") {
    auto chunks = splitChunks(writeOrFail(octahedronFile()));
    putU32(chunks[0].payload, 8, 1u << 24); // baseFaceCount
    SUBCASE("ten bytes of payload") {
        chunks[2].payload = {0x28, 0xB5, 0x2F, 0xFD, 1, 2, 3, 4, 5, 6};
        const TimedRead r = readWithinBudget(joinChunks(chunks));
        CHECK(r.status.code == StatusCode::Invalid);
        CHECK(r.seconds < 1.0);
    }
    SUBCASE("a 17-byte frame that claims 200 MB of content") {
        std::vector<std::uint8_t> frame = {0x28, 0xB5, 0x2F, 0xFD,
                                           0xE0}; // 8-byte content size, single segment
        for (int i = 0; i < 8; ++i) frame.push_back(std::uint8_t(std::uint64_t(200'000'000) >> (8 * i)));
        frame.insert(frame.end(), {0x0B, 0x00, 0x00, 0x00}); // last block, RLE, one byte
        chunks[2].payload = frame;
        const TimedRead r = readWithinBudget(joinChunks(chunks));
        CHECK(r.status.code == StatusCode::Invalid);
        CHECK_MESSAGE(r.status.message.find("claims") != std::string::npos, r.status.message);
        CHECK(r.seconds < 1.0);
    }
    SUBCASE("a frame whose content is too small for the counts") {
        chunks[2].payload = zstdFrame(std::vector<std::uint8_t>(1000, 0));
        const TimedRead r = readWithinBudget(joinChunks(chunks));
        CHECK(r.status.code == StatusCode::Invalid);
        CHECK(r.seconds < 1.0);
    }
}

TEST_CASE("readMrmFailsFastOnHostileSegmentAndCheckpointCounts") {
    const auto chunks = splitChunks(writeOrFail(octahedronFile()));
    {
        auto edited = chunks; // a segment count of 2^31 with a two-byte frame
        edited[4].payload = {0, 0, 0, 0, 0x80, 0x28, 0xB5};
        const TimedRead r = readWithinBudget(joinChunks(edited));
        CHECK(r.status.code == StatusCode::Invalid);
        CHECK(r.seconds < 1.0);
    }
    {
        auto edited = chunks; // the table agrees with that count
        putU64(edited[3].payload, kCheckpointSize + 8, 1ull << 31);
        const TimedRead r = readWithinBudget(joinChunks(edited));
        CHECK(r.status.code == StatusCode::Invalid);
    }
    {
        auto edited = chunks; // S = 2^16 in HEAD: CKPT would be 41·65537 bytes but is not
        putU32(edited[0].payload, 16, 1u << 16);
        CHECK(readWithinBudget(joinChunks(edited)).status.code == StatusCode::Invalid);
        auto bytes = joinChunks(edited);
        const auto ends = chunkEnds(bytes);
        bytes.resize(ends[2] + 8); // CKPT header only, claiming its full size
        putU32(bytes, ends[2] + 4, std::uint32_t(kCheckpointSize * 65537));
        const TimedRead r = readWithinBudget(bytes);
        CHECK(r.status.code == StatusCode::Truncated);
        CHECK(r.seconds < 1.0);
    }
    {
        auto bytes = writeOrFail(octahedronFile()); // an ancillary chunk claiming 2 GiB, cut off
        const auto ends = chunkEnds(bytes);
        bytes.resize(ends[0]);
        const std::uint8_t header[8] = {'b', 'i', 'g', 'g', 0, 0, 0, 0x80};
        bytes.insert(bytes.end(), header, header + 8);
        const TimedRead r = readWithinBudget(bytes);
        CHECK(r.status.code == StatusCode::Truncated);
        bytes[bytes.size() - 1] = 0x81; // past the 2^31 limit
        CHECK(readWithinBudget(bytes).status.code == StatusCode::LimitExceeded);
    }
}
