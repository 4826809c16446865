// The reader on damaged and hostile input: every prefix, every flipped byte, mutations behind
// valid checksums, random garbage and counts that would ask for huge buffers. Each call must
// return a status (never crash, hang or trip a sanitizer), and the status must be the one
// spec §2/§3/§6/§13 imply.
//
// Byte flips (a chunk is type:u8[4] length:varint payload crc:u32, the CRC over type and
// payload): a flip inside a chunk's type, payload or CRC is a ChecksumMismatch (the CRC is
// checked before anything is read from the chunk). A flip in a length varint (1 to 5 bytes
// after the type, not covered by the CRC) either breaks the varint rules of §2 (Invalid),
// claims more than 2^31 bytes (LimitExceeded), or moves the chunk's end: if that end is still
// inside the data, the CRC is read from the wrong place and mismatches; if it runs past the
// data, the file looks like a prefix. Before CKPT a prefix is Truncated. After CKPT the table
// fixes where every SEGM chunk ends, so a header whose extent disagrees is Invalid even with
// its payload cut off, and MEND must be empty. Hence no single flipped byte of a whole file
// reads as Ok.
//
// Hostile counts: nothing in a version 2 file is decompressed, so the counts that could size
// a buffer are HEAD's m, r and S and CKPT's per-segment counts. The range decoders of BASE
// (§15) and SEGM (§16) grow their memory with what they have decoded and stop once they read
// more than 4 bytes past their string (§14.3), so a tiny payload under huge counts must fail
// fast and small; CKPT is sized from S only after its payload has been seen to be big enough.
#include "format/Allocation.h"
#include "format/BaseComplexCoding.h"
#include "format/ByteIO.h"
#include "format/ChunkLayout.h"
#include "format/CoefficientCoding.h"
#include "format/MrmReader.h"
#include "support/MrmFixtures.h"

#include <doctest/doctest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <random>
#include <set>
#include <utility>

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
// only the status, the time and the allocation hook's peak are checked.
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
    // The most bytes the reader's containers (format/Allocation.h: the decoded file, the base
    // complex traversal, the segment being decoded) held at once.
    std::uint64_t peakBytes = 0;
};

TimedRead readWithinBudget(const std::vector<std::uint8_t>& bytes) {
    TimedRead r;
    AllocationHook hook; // no limit: the peak is measured, the address-space cap is the backstop
    const auto start = std::chrono::steady_clock::now();
    {
        AddressSpaceBudget budget(64ull << 20);
        AllocationScope scope(&hook);
        MrmFile out; // destroyed before the hook it allocates through
        r.status = readMrm(bytes.data(), bytes.size(), out);
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.peakBytes = hook.peak;
    CHECK(hook.inUse == 0);
    return r;
}

// E_j of §9 for K⁰ and J, counted here rather than asked of the library: E_0 distinct
// undirected edges, then E_{j+1} = 2E_j + 3F_j with F_j = r·4^j.
std::vector<std::uint64_t> edgesPerLevel(const BaseComplexChunk& base, int levels) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const auto& f : base.faces)
        for (int k = 0; k < 3; ++k) edges.insert(std::minmax(f[k], f[(k + 1) % 3]));
    std::vector<std::uint64_t> e;
    std::uint64_t edgeCount = edges.size(), faces = base.faces.size();
    for (int j = 0; j < levels; ++j) {
        e.push_back(edgeCount);
        edgeCount = 2 * edgeCount + 3 * faces;
        faces *= 4;
    }
    return e;
}

// What an Ok reading must satisfy whatever the input was.
void checkConsistent(const MrmFile& f, std::size_t size) {
    REQUIRE(f.base.faces.size() == f.header.baseFaceCount);
    REQUIRE(f.base.positions.size() == f.header.baseVertexCount);
    for (const auto& face : f.base.faces)
        for (auto c : face) REQUIRE(c < f.header.baseVertexCount);
    REQUIRE(f.checkpoints.size() == std::size_t(f.header.segmentCount) + 1);
    REQUIRE(f.segments.size() == f.reachedCheckpoint);
    REQUIRE(f.reachedCheckpoint <= f.header.segmentCount);
    REQUIRE(f.checkpoints[f.reachedCheckpoint].endOffset <= size);
    REQUIRE(f.checkpoints[0].faces == f.header.baseFaceCount);
    REQUIRE(f.checkpoints[0].vertices == f.header.baseVertexCount);
    for (std::size_t k = 1; k < f.checkpoints.size(); ++k) {
        REQUIRE(f.checkpoints[k].endOffset >= f.checkpoints[k - 1].endOffset + kMinSegmentChunk);
        REQUIRE(f.checkpoints[k].coefficients >= f.checkpoints[k - 1].coefficients);
        REQUIRE(f.checkpoints[k].level < f.header.levels);
        if (k > 1) REQUIRE(f.checkpoints[k].level >= f.checkpoints[k - 1].level);
    }
    const auto edgeCounts = edgesPerLevel(f.base, f.header.levels);
    for (std::size_t i = 0; i < f.segments.size(); ++i) {
        const Segment& s = f.segments[i];
        REQUIRE(s.level < f.header.levels);
        REQUIRE(s.level == f.checkpoints[i + 1].level);
        REQUIRE(s.edges.size() == s.values.size());
        REQUIRE(s.edges.size() == f.checkpoints[i + 1].coefficients - f.checkpoints[i].coefficients);
        for (std::size_t e = 1; e < s.edges.size(); ++e) REQUIRE(s.edges[e - 1] < s.edges[e]);
        if (!s.edges.empty()) REQUIRE(s.edges.back() < edgeCounts[s.level]);
    }
}

StatusCode readCode(const std::vector<std::uint8_t>& bytes) {
    MrmFile out;
    Status s = readMrm(bytes.data(), bytes.size(), out);
    if (s.ok()) checkConsistent(out, bytes.size());
    return s.code;
}

std::size_t indexOf(const std::vector<ChunkSpan>& spans, const ChunkType& type) {
    for (std::size_t i = 0; i < spans.size(); ++i)
        if (spans[i].type == type) return i;
    FAIL("no chunk " << describe(type));
    return 0;
}

// The status a file must get when only the length field of chunk `c` differs from a valid
// file's (see the file comment). afterTable: the chunk comes after CKPT.
StatusCode expectedForDamagedLength(const std::vector<std::uint8_t>& damaged, const ChunkSpan& c,
                                    bool afterTable) {
    const std::size_t n = std::min<std::size_t>(5, damaged.size() - c.start - 4);
    ByteReader r(&damaged[c.start + 4], n);
    std::uint32_t length;
    if (!r.varint(length)) {
        bool continues = n < 5; // a length cut off by the end of the data: a prefix
        for (std::size_t i = 0; i < n; ++i) continues = continues && (damaged[c.start + 4 + i] & 0x80u);
        if (!continues) return StatusCode::Invalid; // §2: too long, ≥ 2^32 or non-minimal
        return afterTable ? StatusCode::Ok : StatusCode::Truncated;
    }
    if (length > (1ull << 31)) return StatusCode::LimitExceeded;
    if (c.start + 4 + r.position() + std::uint64_t(length) + 4 <= damaged.size())
        return StatusCode::ChecksumMismatch;
    return afterTable ? StatusCode::Invalid : StatusCode::Truncated;
}

// HEAD's payload with m, r and S replaced (the varints may change size; the rest is kept).
std::vector<std::uint8_t> headWithCounts(const std::vector<std::uint8_t>& head, std::uint32_t m,
                                         std::uint32_t r, std::uint32_t segments) {
    ByteReader in(head.data(), head.size());
    std::uint8_t wavelet, levels;
    std::uint32_t oldM, oldR, oldS;
    REQUIRE((in.u8(wavelet) && in.u8(levels) && in.varint(oldM) && in.varint(oldR) && in.varint(oldS)));
    std::vector<std::uint8_t> out;
    ByteWriter w(out);
    w.u8(wavelet), w.u8(levels), w.varint(m), w.varint(r), w.varint(segments);
    w.bytes(in.current(), in.remaining());
    return out;
}

// A HEAD payload from scratch: lifted wavelet, the unit box, every level's step = baseStep.
std::vector<std::uint8_t> headPayload(int levels, std::uint32_t m, std::uint32_t r, std::uint32_t segments) {
    std::vector<std::uint8_t> out;
    ByteWriter w(out);
    w.u8(1), w.u8(std::uint8_t(levels)), w.varint(m), w.varint(r), w.varint(segments);
    for (float v : {-1.f, -1.f, -1.f, 1.f, 1.f, 1.f, 0.001f, 0.01f}) w.f32(v);
    for (double v : {0.0, 0.0, 0.0, 0.5}) w.f64(v);
    for (int j = 0; j < levels; ++j) w.u8(0);
    return out;
}

std::vector<std::uint8_t> lengthVarint(std::uint64_t v) { // up to 2^35 − 1, so also the invalid ones
    std::vector<std::uint8_t> out;
    do {
        out.push_back(std::uint8_t((v & 0x7F) | (v >= 0x80 ? 0x80 : 0)));
        v >>= 7;
    } while (v != 0);
    return out;
}

// A chunk header alone: type and a length varint of the given bytes.
void appendHeader(std::vector<std::uint8_t>& bytes, const char (&type)[5],
                  const std::vector<std::uint8_t>& length) {
    bytes.insert(bytes.end(), type, type + 4);
    bytes.insert(bytes.end(), length.begin(), length.end());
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
        checkConsistent(out, len);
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
        CHECK(out.base.positions == full.base.positions);
        CHECK(out.name == full.name);
        CHECK(out.checkpoints.size() == full.checkpoints.size());
    }
    MrmFile out;
    CHECK(readMrm(bytes.data(), bytes.size(), out).ok());
    CHECK(out.complete);
}

TEST_CASE("readMrmRejectsEveryFlippedByteOfAWholeFile") {
    MrmFile longName = octahedronFile(); // a 300-byte name: a two-byte length varint
    longName.name = std::string(296, 'n') + ".obj";
    const std::vector<std::uint8_t> files[] = {writeOrFail(octahedronFile()), writeOrFail(longName)};
    for (const auto& bytes : files) {
        CAPTURE(bytes.size());
        const auto spans = framing(bytes);
        const std::size_t ckpt = indexOf(spans, kCkpt);
        std::vector<int> role(bytes.size(), 0); // 0 preamble, 1 type/payload/crc, 2 length
        std::vector<std::size_t> chunkOf(bytes.size(), 0);
        for (std::size_t c = 0; c < spans.size(); ++c) {
            for (std::size_t b = spans[c].start; b < spans[c].end(); ++b) role[b] = 1, chunkOf[b] = c;
            for (std::size_t b = spans[c].start + 4; b < spans[c].payloadStart(); ++b) role[b] = 2;
        }
        REQUIRE(spans.back().end() == bytes.size());
        std::size_t lengthBytes = 0;
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            lengthBytes += role[i] == 2;
            for (std::uint8_t mask : {0x01, 0x20, 0x40, 0x80, 0xFF}) {
                CAPTURE(i);
                CAPTURE(int(mask));
                auto damaged = bytes;
                damaged[i] ^= mask;
                const StatusCode code = readCode(damaged);
                CAPTURE(statusCodeName(code));
                CHECK(code != StatusCode::Ok);
                if (i < 8)
                    CHECK(code == StatusCode::BadSignature);
                else if (i < kPreambleSize)
                    CHECK(code == StatusCode::UnsupportedVersion);
                else if (role[i] == 1)
                    CHECK(code == StatusCode::ChecksumMismatch);
                else
                    CHECK(code == expectedForDamagedLength(damaged, spans[chunkOf[i]], chunkOf[i] > ckpt));
            }
        }
        CHECK(lengthBytes >= spans.size()); // every chunk has a length of at least one byte
    }
    CHECK(framing(files[1])[1].lengthBytes == 2);
}

TEST_CASE("readMrmRejectsFlippedPayloadByteWithChecksumError") {
    const auto bytes = writeOrFail(octahedronFile());
    const auto chunks = splitChunks(bytes);
    const auto spans = framing(bytes);
    REQUIRE(chunks.size() == spans.size());
    std::size_t flipped = 0;
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        REQUIRE(spans[c].payloadSize == chunks[c].payload.size());
        const std::size_t start = spans[c].start;
        for (std::size_t b = spans[c].payloadStart(); b < spans[c].end() - 4; ++b) {
            auto damaged = bytes;
            damaged[b] ^= 0x04;
            MrmFile out;
            Status s = readMrm(damaged.data(), damaged.size(), out);
            CHECK(s.code == StatusCode::ChecksumMismatch);
            CHECK(s.message.find(describe(chunks[c].type)) != std::string::npos);
            CHECK(s.message.find("offset " + std::to_string(start)) != std::string::npos);
            ++flipped;
        }
    }
    CHECK(flipped > 0);
}

TEST_CASE("readMrmRejectsACutSegmentWhoseLengthDisagreesWithTheCheckpointTable") {
    const auto bytes = writeOrFail(octahedronFile());
    const auto spans = framing(bytes); // HEAD name BASE CKPT SEGM×5 MEND
    REQUIRE(spans.size() == 10);
    const ChunkSpan& third = spans[6]; // segment 3 (three coefficients)
    REQUIRE(third.type == kSegm);
    REQUIRE(third.lengthBytes == 1);
    REQUIRE(third.payloadSize >= 3);
    const std::size_t cut = third.payloadStart() + 2; // its payload is cut off
    std::vector<std::uint8_t> prefix(bytes.begin(), bytes.begin() + std::ptrdiff_t(cut));
    CHECK(readCode(prefix) == StatusCode::Ok); // a real prefix, reaching checkpoint 2
    {
        auto shorter = prefix;
        shorter[third.start + 4] ^= 0x01; // segment 3's length: its payload is still cut off
        CHECK(readCode(shorter) == StatusCode::Invalid);
    }
    {
        // A five-byte length claiming 2^31 bytes: still a header that the table refutes.
        std::vector<std::uint8_t> longer(bytes.begin(), bytes.begin() + std::ptrdiff_t(third.start));
        appendHeader(longer, "SEGM", lengthVarint(1ull << 31));
        CHECK(readCode(longer) == StatusCode::Invalid);
        longer.insert(longer.end(), bytes.begin() + std::ptrdiff_t(third.payloadStart()),
                      bytes.begin() + std::ptrdiff_t(cut));
        CHECK(readCode(longer) == StatusCode::Invalid);
    }
    {
        // The length's first byte only, with its continuation bit: nothing to check yet.
        std::vector<std::uint8_t> inLength(bytes.begin(), bytes.begin() + std::ptrdiff_t(third.start));
        appendHeader(inLength, "SEGM", {0x80});
        CHECK(readCode(inLength) == StatusCode::Ok);
    }
    const ChunkSpan& mend = spans[9];
    REQUIRE(mend.type == kMend);
    std::vector<std::uint8_t> withoutMend(bytes.begin(), bytes.begin() + std::ptrdiff_t(mend.end() - 1));
    CHECK(readCode(withoutMend) == StatusCode::Ok);
    withoutMend[mend.start + 4] = 1; // MEND claiming a payload
    CHECK(readCode(withoutMend) == StatusCode::Invalid);
    // An ancillary chunk after segment 1 that would overlap segment 2, with its payload cut off.
    std::vector<std::uint8_t> ancillary(bytes.begin(), bytes.begin() + std::ptrdiff_t(spans[4].end()));
    appendHeader(ancillary, "junk", lengthVarint(0xFFFF));
    CHECK(readCode(ancillary) == StatusCode::Invalid);
    // §6: an ancillary chunk before segment k must end at least 9 bytes (the smallest SEGM
    // chunk) before endOffset_k. With its payload cut off, one that does is a prefix; one that
    // ends a byte later is Invalid. Segment 3 is the largest, so the room is before it.
    MrmFile full;
    REQUIRE(readMrm(bytes.data(), bytes.size(), full).ok());
    const std::uint64_t room = full.checkpoints[3].endOffset - full.checkpoints[2].endOffset;
    REQUIRE(room == third.end() - third.start);
    REQUIRE(room >= 2 * kMinChunkSize);
    const std::uint64_t fits = room - 2 * kMinChunkSize; // a payload whose chunk ends at endOffset_3 − 9
    REQUIRE(varintSize(fits + 1) == 1);
    for (std::uint64_t payload : {fits, fits + 1}) {
        CAPTURE(payload);
        std::vector<std::uint8_t> tight(bytes.begin(), bytes.begin() + std::ptrdiff_t(third.start));
        appendHeader(tight, "junk", lengthVarint(payload));
        CHECK(readCode(tight) == (payload == fits ? StatusCode::Ok : StatusCode::Invalid));
    }
}

TEST_CASE("readMrmRejectsChunkLengthsThatBreakTheVarintRules") {
    // The CRC does not cover the length, so only §2's rules stop another spelling of it.
    const auto bytes = writeOrFail(octahedronFile());
    const auto spans = framing(bytes);
    for (std::size_t c : {std::size_t(0), spans.size() - 1}) { // HEAD (before CKPT) and MEND (after)
        CAPTURE(describe(spans[c].type));
        const ChunkSpan& s = spans[c];
        REQUIRE(s.lengthBytes == 1);
        auto respelled = [&](std::vector<std::uint8_t> length) {
            std::vector<std::uint8_t> out(bytes.begin(), bytes.begin() + std::ptrdiff_t(s.start + 4));
            out.insert(out.end(), length.begin(), length.end());
            out.insert(out.end(), bytes.begin() + std::ptrdiff_t(s.payloadStart()), bytes.end());
            return out;
        };
        const std::uint8_t n = bytes[s.start + 4];
        CHECK(readCode(respelled({n})) == StatusCode::Ok);
        CHECK(readCode(respelled({std::uint8_t(n | 0x80), 0x00})) == StatusCode::Invalid); // non-minimal
        CHECK(readCode(respelled({std::uint8_t(n | 0x80), 0x80, 0x80, 0x80, 0x00})) == StatusCode::Invalid);
        CHECK(readCode(respelled({std::uint8_t(n | 0x80), 0x80, 0x80, 0x80, 0x80, 0x00})) ==
              StatusCode::Invalid); // six bytes
        CHECK(readCode(respelled({std::uint8_t(n | 0x80), 0x80, 0x80, 0x80, 0x10})) ==
              StatusCode::Invalid); // n + 2^32: beyond a u32
    }
}

TEST_CASE("readMrmSurvivesMutationsBehindValidChecksums") {
    // Every chunk's payload mutated in place (the range-coded BASE and SEGM strings included:
    // version 2 has no compression layer to get through first) and framed with a fresh CRC.
    const auto chunks = splitChunks(writeOrFail(octahedronFile()));
    int okCount = 0, total = 0;
    auto tally = [&](const std::vector<RawChunk>& edited, bool fixOffsets) {
        ++total;
        const StatusCode code = readCode(joinChunks(edited, fixOffsets));
        CHECK(code != StatusCode::ChecksumMismatch); // the CRCs are fresh
        if (code == StatusCode::Ok) ++okCount;
        return code;
    };
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        CAPTURE(describe(chunks[c].type));
        const std::vector<std::uint8_t>& raw = chunks[c].payload;
        int rejected = 0;
        for (std::size_t b = 0; b < raw.size(); ++b)
            for (std::uint8_t mask : {0x01, 0x02, 0x40, 0x80, 0xFF}) {
                CAPTURE(b);
                CAPTURE(int(mask));
                auto edited = chunks;
                edited[c].payload[b] ^= mask;
                // The payload keeps its size, so CKPT's segment sizes are left as they are
                // (and a mutated CKPT keeps its mutation).
                rejected += tally(edited, false) != StatusCode::Ok;
            }
        if (!raw.empty()) CHECK(rejected > 0);
        // The payload one byte shorter and one byte longer, CKPT's segment sizes following.
        if (!raw.empty() && chunks[c].type != kCkpt) {
            auto edited = chunks;
            edited[c].payload.pop_back();
            tally(edited, true);
        }
        for (std::uint8_t extra : {0x00, 0x5A, 0xFF}) {
            auto edited = chunks;
            edited[c].payload.push_back(extra);
            const StatusCode code = tally(edited, chunks[c].type != kCkpt);
            // Fixed-layout payloads are consumed exactly (§4, §6), MEND is empty (§8) and an
            // empty segment has an empty string (§7).
            if (chunks[c].type == kHead || chunks[c].type == kCkpt || chunks[c].type == kMend ||
                (chunks[c].type == kSegm && raw.empty()))
                CHECK(code == StatusCode::Invalid);
        }
    }
    MESSAGE(okCount << " of " << total << " checksum-valid mutations still read as Ok");
    CHECK(okCount < total);
}

TEST_CASE("readMrmOfRandomDamageNeverMisbehaves") {
    const auto bytes = writeOrFail(octahedronFile());
    std::mt19937 rng(20261222);
    for (int trial = 0; trial < 3000; ++trial) {
        auto damaged = bytes;
        const int flips = 1 + int(rng() % 8);
        for (int f = 0; f < flips; ++f) damaged[rng() % damaged.size()] = std::uint8_t(rng());
        if (rng() % 3 == 0) damaged.resize(rng() % damaged.size());
        if (rng() % 4 == 0 && damaged.size() >= kPreambleSize) // keep the preamble so the chunk code runs
            std::copy(bytes.begin(), bytes.begin() + kPreambleSize, damaged.begin());
        readCode(damaged);
    }
    // Mutations behind valid CRCs: random bytes of random chunks, reframed.
    const auto chunks = splitChunks(bytes);
    for (int trial = 0; trial < 3000; ++trial) {
        auto edited = chunks;
        const int flips = 1 + int(rng() % 4);
        for (int f = 0; f < flips; ++f) {
            auto& p = edited[rng() % edited.size()].payload;
            if (!p.empty()) p[rng() % p.size()] = std::uint8_t(rng());
        }
        readCode(joinChunks(edited, false));
    }
    std::vector<std::uint8_t> garbage(bytes.begin(), bytes.begin() + kPreambleSize);
    for (int i = 0; i < 4096; ++i) garbage.push_back(std::uint8_t(rng()));
    CHECK(readCode(garbage) != StatusCode::Ok);
}

TEST_CASE("readMrmFailsFastOnHostileBaseCountsWithoutLargeAllocations") {
    // m = r = 2^24 in HEAD: a reader that sized its arrays from the counts would need hundreds of
    // megabytes (12 bytes per face and per vertex alone); each BASE payload below is tiny, so
    // its decoding must stop where the string runs out.
    auto chunks = splitChunks(writeOrFail(octahedronFile()));
    REQUIRE(chunks[0].type == kHead);
    REQUIRE(chunks[2].type == kBase);
    chunks[0].payload = headWithCounts(chunks[0].payload, 1u << 24, 1u << 24, 5);
    auto readWithBase = [&](std::vector<std::uint8_t> base) {
        auto edited = chunks;
        edited[2].payload = std::move(base);
        const TimedRead r = readWithinBudget(joinChunks(edited));
        CAPTURE(r.status.message);
        CAPTURE(r.peakBytes);
        CHECK(r.status.code == StatusCode::Invalid);
        CHECK(r.seconds < 1.0);
        CHECK(r.peakBytes < (16u << 20));
        return r;
    };
    SUBCASE("ten bytes of payload") {
        readWithBase({0x28, 0xB5, 0x2F, 0xFD, 1, 2, 3, 4, 5, 6});
    }
    SUBCASE("an empty payload") {
        readWithBase({});
    }
    SUBCASE("a payload that starts with FF FF FF FF") {
        readWithBase({0xFF, 0xFF, 0xFF, 0xFF, 0x00});
    }
    SUBCASE("the octahedron's own code, too small for the counts") {
        readWithBase(chunks[2].payload);
    }
    SUBCASE("the first 16 bytes of a code whose faces cost almost nothing") {
        // A disk grown in the traversal's own order (§15.4): every gate the cursor reaches has
        // a face across whose third vertex is new and exactly at its prediction (all positions
        // are 0). Every face is then the same few most probable symbols, a few thousandths of
        // a bit each: the most faces per byte that a hostile BASE payload can ask for.
        BaseComplexChunk disk;
        const std::uint32_t faceCount = 100000;
        disk.positions = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
        disk.faces = {{0, 1, 2}};
        for (std::size_t side = 0; disk.faces.size() < faceCount; ++side) {
            if (side >= 3 && side % 3 == 0) continue; // side 0 of a later face runs back across its gate
            const auto f = disk.faces[side / 3];
            const std::uint32_t a = f[side % 3], b = f[(side + 1) % 3];
            disk.faces.push_back({b, a, std::uint32_t(disk.positions.size())});
            disk.positions.push_back({0, 0, 0});
        }
        std::vector<std::uint8_t> code;
        BaseComplexOrder order;
        REQUIRE(encodeBaseComplex(disk, code, order).ok());
        MESSAGE("a disk of " << disk.faces.size() << " faces codes to " << code.size() << " bytes");
        REQUIRE(code.size() > 16);
        REQUIRE(code.size() < 1000);
        auto honest = chunks; // the whole code with its own counts is a valid BASE
        honest[0].payload = headWithCounts(chunks[0].payload, std::uint32_t(disk.positions.size()),
                                           std::uint32_t(disk.faces.size()), 5);
        honest[2].payload = code;
        CHECK(readCode(joinChunks(honest)) == StatusCode::Ok);
        const std::vector<std::uint8_t> head16(code.begin(), code.begin() + 16);
        readWithBase(head16);
        honest[2].payload = head16; // and cut short under them
        CHECK(readWithinBudget(joinChunks(honest)).status.code == StatusCode::Invalid);
    }
}

TEST_CASE("readMrmFailsFastOnHostileSegmentAndCheckpointCounts") {
    const auto chunks = splitChunks(writeOrFail(octahedronFile()));
    REQUIRE(chunks[3].type == kCkpt);
    std::vector<CheckpointRecord> table;
    REQUIRE(parseCheckpointTable(chunks[3].payload, table));
    REQUIRE(table.size() == 6);
    SUBCASE("a count above E_j, or above what the segment holds, is refused") {
        // Segment 1 is of level 0 (E_0 = 12), segment 3 of level 1 (E_1 = 48).
        // 12 and 48 claim every edge of the level where 4 and 3 coefficients are coded (the
        // segment decoder refuses them); 13 and up exceed E_j (the table does).
        for (auto [k, count] : {std::pair{1, 12u}, std::pair{1, 13u}, std::pair{1, 1u << 31},
                                std::pair{1, 0xFFFFFFFFu}, std::pair{3, 48u}, std::pair{3, 49u}}) {
            CAPTURE(k);
            CAPTURE(count);
            auto edited = chunks;
            auto records = table;
            records[std::size_t(k)].count = count;
            edited[3].payload = checkpointTable(records);
            const TimedRead r = readWithinBudget(joinChunks(edited));
            CHECK(r.status.code == StatusCode::Invalid);
            CHECK(r.seconds < 1.0);
            CHECK(r.peakBytes < (1u << 20));
        }
    }
    SUBCASE("a count of E_13 with a tiny payload fails fast") {
        // J = 14 over the octahedron: 13 empty segments for levels 0..12, then one of level 13,
        // whose E_13 = 12·4^13 = 3·2^28 edges is just within the reader's default face limit.
        // Decoding that many coefficients would take 16 bytes each, about 13 GB.
        const std::uint64_t e13 = edgesPerLevel(octahedronFile().base, 14)[13];
        REQUIRE(e13 == 805306368u);
        REQUIRE(e13 == 3 * ReadOptions{}.maxFaces);
        // J levels, segments 1..J−1 empty, segment J (level J−1) with the given count and payload.
        auto fileWith = [&](int levels, std::uint32_t count, const std::vector<std::uint8_t>& payload) {
            std::vector<RawChunk> out = {chunks[0], chunks[2]};
            out[0].payload = headPayload(levels, 6, 8, std::uint32_t(levels));
            std::vector<CheckpointRecord> records = {table[0]};
            for (int k = 1; k <= levels; ++k) {
                CheckpointRecord c;
                c.levelIncrease = k == 1 ? 0 : 1;
                c.count = k == levels ? count : 0;
                c.segmentBytes = 9; // fixed by joinChunks
                c.errorBound = 0.5f;
                records.push_back(c);
            }
            out.push_back({kCkpt, checkpointTable(records)});
            for (int k = 1; k < levels; ++k) out.push_back({kSegm, {}});
            out.push_back({kSegm, payload});
            out.push_back({kMend, {}});
            return joinChunks(out);
        };
        auto check = [&](std::uint32_t count, const std::vector<std::uint8_t>& payload, StatusCode expected) {
            const TimedRead r = readWithinBudget(fileWith(14, count, payload));
            CAPTURE(count);
            CAPTURE(payload.size());
            CAPTURE(r.status.message);
            CAPTURE(r.peakBytes);
            CHECK(r.status.code == expected);
            CHECK(r.seconds < 1.0);
            CHECK(r.peakBytes < (16u << 20));
        };
        check(std::uint32_t(e13), {0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE}, StatusCode::Invalid);
        check(std::uint32_t(e13), {}, StatusCode::Invalid);
        // The cheapest coefficients there are: consecutive edges, all components zero, a few
        // hundredths of a bit each. Honest about its count the string is a valid segment.
        Segment cheap;
        const std::uint32_t n = 100000;
        for (std::uint32_t e = 0; e < n; ++e) cheap.edges.push_back(e), cheap.values.push_back({0, 0, 0});
        std::vector<std::uint8_t> code;
        encodeSegment(cheap, code);
        MESSAGE(n << " zero coefficients code to " << code.size() << " bytes");
        check(n, code, StatusCode::Ok);
        check(std::uint32_t(e13), code, StatusCode::Invalid);
        // Not n + 1: one more most probable coefficient can fit in what the final interval
        // leaves, and then the same bytes are a valid string of n + 1 (§14.3). Twice n needs
        // about as many bytes again as the string has.
        check(2 * n, code, StatusCode::Invalid);
        // One level further, E_14 = 3·2^30 is past that limit: a segment of it is refused
        // before anything is decoded, whatever count it claims.
        const std::uint64_t e14 = edgesPerLevel(octahedronFile().base, 15)[14];
        REQUIRE(e14 == 3221225472u);
        const TimedRead r = readWithinBudget(fileWith(15, std::uint32_t(e14), code));
        CHECK(r.status.code == StatusCode::LimitExceeded);
        CHECK(r.seconds < 1.0);
        CHECK(r.peakBytes < (1u << 20));
    }
    SUBCASE("S = 2^16 with a CKPT too short for it is refused before the table is allocated") {
        // 65 537 checkpoints need at least 4 + 9·65 536 bytes of CKPT (and would take about
        // 3 MB as records); the octahedron's has 5.
        auto edited = chunks;
        edited[0].payload = headWithCounts(chunks[0].payload, 6, 8, 1u << 16);
        {
            const TimedRead r = readWithinBudget(joinChunks(edited));
            CHECK(r.status.code == StatusCode::Invalid);
            CHECK(r.peakBytes < (1u << 20));
        }
        {
            auto padded = edited; // one byte short of the smallest possible table
            padded[3].payload.resize(4 + 9 * (std::size_t(1) << 16) - 1, 0);
            const TimedRead r = readWithinBudget(joinChunks(padded, false));
            CHECK(r.status.code == StatusCode::Invalid);
            CHECK_MESSAGE(r.status.message.find("cannot hold") != std::string::npos, r.status.message);
            CHECK(r.peakBytes < (1u << 20));
        }
        // The CKPT header alone, claiming the largest table S = 2^16 can have (4 bytes, then 39
        // per checkpoint) and then 2^31: a prefix that has no checkpoint yet.
        auto bytes = joinChunks(edited);
        const auto spans = framing(bytes);
        REQUIRE(spans[3].type == kCkpt);
        bytes.resize(spans[3].start);
        for (std::uint64_t claimed : {4 + 39 * (std::uint64_t(1) << 16), std::uint64_t(1) << 31}) {
            CAPTURE(claimed);
            auto cut = bytes;
            appendHeader(cut, "CKPT", lengthVarint(claimed));
            const TimedRead r = readWithinBudget(cut);
            CHECK(r.status.code == StatusCode::Truncated);
            CHECK(r.seconds < 1.0);
            CHECK(r.peakBytes < (1u << 20));
        }
    }
    SUBCASE("an ancillary chunk claiming 2 GiB") {
        auto bytes = writeOrFail(octahedronFile());
        const auto spans = framing(bytes);
        auto afterHead =
            std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + std::ptrdiff_t(spans[0].end()));
        auto withHeader = [&](const std::vector<std::uint8_t>& length) {
            auto out = afterHead;
            appendHeader(out, "bigg", length);
            return readWithinBudget(out);
        };
        const TimedRead cut = withHeader(lengthVarint(1ull << 31)); // the largest payload allowed, cut off
        CHECK(cut.status.code == StatusCode::Truncated);
        CHECK(cut.seconds < 1.0);
        CHECK(withHeader(lengthVarint((1ull << 31) + 1)).status.code == StatusCode::LimitExceeded);
        CHECK(withHeader(lengthVarint(0xFFFFFFFFull)).status.code == StatusCode::LimitExceeded);
        CHECK(withHeader(lengthVarint(1ull << 32)).status.code == StatusCode::Invalid); // not a u32 varint
        CHECK(withHeader({0x80, 0x80}).status.code == StatusCode::Truncated); // the length itself cut off
        // After CKPT an ancillary chunk must end 9 bytes before endOffset_1: 2 GiB cannot.
        std::vector<std::uint8_t> afterTable(bytes.begin(), bytes.begin() + std::ptrdiff_t(spans[3].end()));
        appendHeader(afterTable, "bigg", lengthVarint(1ull << 31));
        CHECK(readWithinBudget(afterTable).status.code == StatusCode::Invalid);
    }
}
