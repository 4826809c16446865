// Hostile-input guarantees of issue 6 on a real encoded file (cat_head at 1 %, encoded by the
// CLI), through the whole decoder core: readMrm and then LodDecoder with the output written
// into caller buffers. tests/test_mrm_robustness.cpp covers the reader alone on the
// hand-built octahedron; here every damaged file also goes through synthesis.
//
// - Every truncation decodes exactly the last checkpoint it reaches (with the CKPT face and
//   vertex counts) or is Truncated before the end of CKPT.
// - Every single-bit flip and every single-byte corruption (the byte XOR each of 1..255) is
//   detected: none reads as Ok. The reasons (spec §2, §3, §6, §13): the preamble is checked
//   exactly (signature: BadSignature; version: UnsupportedVersion); the CRC-32 covers every
//   chunk's type and payload, ancillary ones included, and detects every error confined to
//   32 bits, so a damaged type, payload or CRC byte is a ChecksumMismatch. The length, a
//   varint of 1 to 5 bytes after the type, is not covered by the CRC: a damaged length byte
//   breaks the varint rules (Invalid), passes the 2^31 limit (LimitExceeded), or moves the
//   chunk's end, so the CRC is read from the wrong bytes (ChecksumMismatch) or the chunk runs
//   past the data, which before CKPT is Truncated and after it contradicts the table's
//   endOffset (Invalid). The file has no padding and no bytes after MEND, so no byte is
//   exempt.
// - Mutations of the range-coded BASE and SEGM payloads behind valid CRCs (nothing in a
//   version 2 file is decompressed, so the decoders see the mutated bits directly) are either
//   rejected or decode to a usable mesh with the counts CKPT promised.
// - A checksum mismatch and an unknown version each have their own code.
#include "codec/decode/Decoder.h"
#include "format/ByteIO.h"
#include "format/ChunkLayout.h"
#include "format/MrmReader.h"
#include "support/MrmFixtures.h"
#include "support/RunCli.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace mrmesh;
using namespace mrmesh::format;
using namespace mrmesh::test;

namespace {

// cat_head.obj encoded once per test process: 6 levels, about 1 KB.
const std::vector<std::uint8_t>& catHeadMrm() {
    static const std::vector<std::uint8_t> bytes = [] {
        const auto path = scratchDir("corruption") / "cat_head.mrm";
        const CliResult r = runCli({"encode", std::string(MRMESH_SOURCE_DIR) + "/data/cat_head.obj",
                                    path.string(), "--eps1", "1%", "--eps2", "1%", "--quiet"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        std::ifstream f(path, std::ios::binary);
        return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    }();
    return bytes;
}

struct Outcome {
    StatusCode code = StatusCode::Ok;
    std::uint32_t checkpoint = 0;
    std::uint64_t vertices = 0, faces = 0;
};

// readMrm, then the default (Complete, adaptive) decode into caller buffers. An Ok result must
// be a usable mesh: finite positions, indices that address them, the counts CKPT promised.
Outcome readAndDecode(const std::uint8_t* data, std::size_t size, MrmFile& file) {
    const Status read = readMrm(data, size, file);
    if (!read.ok()) {
        if (read.message.empty()) FAIL_CHECK("a failure without a message: " << statusCodeName(read.code));
        return {read.code};
    }
    decode::LodDecoder decoder;
    const Status prepared = decoder.prepare(file, {});
    if (!prepared.ok()) {
        if (prepared.message.empty() || decoder.vertexCount() != 0)
            FAIL_CHECK("a failed decode without a message or with output: " << statusCodeName(prepared.code));
        return {prepared.code};
    }
    Outcome o{StatusCode::Ok, decoder.checkpoint(), decoder.vertexCount(), decoder.triangleCount()};
    std::vector<double> positions(3 * o.vertices);
    std::vector<float> normals(3 * o.vertices);
    std::vector<std::uint32_t> indices(3 * o.faces);
    decoder.writePositions(positions.data());
    decoder.writeNormals(normals.data());
    decoder.writeIndices(indices.data());
    bool finite = true, inRange = true;
    for (double x : positions) finite = finite && std::isfinite(x);
    for (std::uint32_t v : indices) inRange = inRange && v < o.vertices;
    REQUIRE(finite);
    REQUIRE(inRange);
    const Checkpoint& cp = file.checkpoints[o.checkpoint];
    REQUIRE(o.faces == cp.faces);
    REQUIRE(o.vertices == cp.vertices);
    return o;
}

Outcome readAndDecode(const std::vector<std::uint8_t>& bytes) {
    MrmFile file;
    return readAndDecode(bytes.data(), bytes.size(), file);
}

// Framed: a chunk's type, payload or CRC. A length byte is before or after the checkpoint
// table depending on its chunk.
enum class Role { Signature, Version, Framed, LengthBeforeTable, LengthAfterTable };

std::vector<Role> byteRoles(const std::vector<std::uint8_t>& bytes) {
    std::vector<Role> role(bytes.size(), Role::Framed);
    for (std::size_t b = 0; b < kPreambleSize; ++b) role[b] = b < 8 ? Role::Signature : Role::Version;
    bool afterTable = false;
    std::size_t lengthBytes = 0;
    for (const ChunkSpan& c : framing(bytes)) {
        for (std::size_t b = c.start + 4; b < c.payloadStart(); ++b)
            role[b] = afterTable ? Role::LengthAfterTable : Role::LengthBeforeTable, ++lengthBytes;
        afterTable = afterTable || c.type == kCkpt;
    }
    REQUIRE(afterTable);
    REQUIRE(lengthBytes > 0);
    return role;
}

// The detection rule of the file comment for a damaged byte of the given role. A plain
// predicate, asserted only when it fails: the corruption loops decode about 250 000 files.
bool detectedAsExpected(StatusCode code, Role role) {
    switch (role) {
    case Role::Signature:
        return code == StatusCode::BadSignature;
    case Role::Version:
        return code == StatusCode::UnsupportedVersion;
    case Role::Framed:
        return code == StatusCode::ChecksumMismatch;
    case Role::LengthBeforeTable:
        return code == StatusCode::ChecksumMismatch || code == StatusCode::Truncated ||
               code == StatusCode::Invalid || code == StatusCode::LimitExceeded;
    case Role::LengthAfterTable: // a damaged header never passes for a prefix once the table is known
        return code == StatusCode::ChecksumMismatch || code == StatusCode::Invalid ||
               code == StatusCode::LimitExceeded;
    }
    return false;
}

// Every byte of the file XOR each mask; returns how many damaged files were decoded.
std::size_t checkEveryCorruption(const std::vector<unsigned>& masks) {
    const auto& bytes = catHeadMrm();
    const std::vector<Role> role = byteRoles(bytes);
    auto damaged = bytes;
    std::size_t decoded = 0;
    for (std::size_t i = 0; i < bytes.size(); ++i)
        for (unsigned mask : masks) {
            damaged[i] = std::uint8_t(bytes[i] ^ mask);
            const StatusCode code = readAndDecode(damaged).code;
            ++decoded;
            if (!detectedAsExpected(code, role[i])) {
                CAPTURE(i);
                CAPTURE(mask);
                CAPTURE(int(role[i]));
                FAIL_CHECK("not detected as expected: " << statusCodeName(code));
            }
            damaged[i] = bytes[i];
        }
    return decoded;
}

} // namespace

TEST_CASE("everyTruncationOfARealFileDecodesItsLastReachedCheckpointOrIsTruncated") {
    const auto& bytes = catHeadMrm();
    MrmFile full;
    const Outcome whole = readAndDecode(bytes.data(), bytes.size(), full);
    REQUIRE(whole.code == StatusCode::Ok);
    REQUIRE(full.complete);
    REQUIRE(full.header.segmentCount >= 4);
    CHECK(whole.checkpoint == full.header.segmentCount);
    std::uint32_t decodedCheckpoints = 0;
    for (std::size_t len = 0; len < bytes.size(); ++len) {
        CAPTURE(len);
        MrmFile prefix;
        const Outcome o = readAndDecode(bytes.data(), len, prefix);
        if (len < full.checkpoints[0].endOffset) {
            CHECK(o.code == StatusCode::Truncated);
            continue;
        }
        REQUIRE(o.code == StatusCode::Ok);
        std::uint32_t expected = 0;
        for (std::uint32_t k = 0; k < full.checkpoints.size(); ++k)
            if (full.checkpoints[k].endOffset <= len) expected = k;
        CHECK(o.checkpoint == expected);
        CHECK_FALSE(prefix.complete);
        if (full.checkpoints[expected].endOffset == len) ++decodedCheckpoints;
    }
    CHECK(decodedCheckpoints == full.checkpoints.size()); // each checkpoint's own prefix was among them
}

TEST_CASE("everySingleBitFlipOfARealFileIsDetected") {
    std::vector<unsigned> bits;
    for (int b = 0; b < 8; ++b) bits.push_back(1u << b);
    CHECK(checkEveryCorruption(bits) == 8 * catHeadMrm().size());
}

TEST_CASE("everySingleByteCorruptionOfARealFileIsDetected") {
    std::vector<unsigned> masks;
    for (unsigned m = 1; m < 256; ++m) masks.push_back(m);
    CHECK(checkEveryCorruption(masks) == 255 * catHeadMrm().size());
}

TEST_CASE("mutationsOfARealFilesRangeCodedPayloadsBehindValidChecksumsAreRejectedOrDecode") {
    // Each bit of the BASE and SEGM strings flipped, the chunk framed again with a fresh CRC
    // (its size, so every offset, is unchanged): the damage reaches the range decoders of §15
    // and §16 and, when the reader accepts it, the synthesis. readAndDecode asserts that an Ok
    // outcome is a usable mesh with the face and vertex counts of its CKPT checkpoint.
    const auto& bytes = catHeadMrm();
    const auto chunks = splitChunks(bytes);
    std::size_t segments = 0, mutations = 0, okOutcomes = 0;
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        if (chunks[c].type != kBase && chunks[c].type != kSegm) continue;
        segments += chunks[c].type == kSegm;
        CAPTURE(c);
        std::size_t rejected = 0;
        const std::size_t n = chunks[c].payload.size();
        auto edited = chunks;
        for (std::size_t b = 0; b < n; ++b)
            for (int bit = 0; bit < 8; ++bit) {
                edited[c].payload[b] = std::uint8_t(chunks[c].payload[b] ^ (1u << bit));
                const StatusCode code = readAndDecode(joinChunks(edited, false)).code;
                ++mutations;
                if (code == StatusCode::Ok) {
                    ++okOutcomes;
                } else {
                    ++rejected;
                    if (code != StatusCode::Invalid) {
                        CAPTURE(b);
                        CAPTURE(bit);
                        FAIL_CHECK("a checksum-valid mutation reported as " << statusCodeName(code));
                    }
                }
                edited[c].payload[b] = chunks[c].payload[b];
            }
        if (n > 0) CHECK(rejected > 0);
    }
    CHECK(segments >= 4);
    MESSAGE(okOutcomes << " of " << mutations << " checksum-valid payload mutations decoded");
    CHECK(okOutcomes < mutations);
}

TEST_CASE("aChecksumMismatchAndAnUnknownVersionHaveTheirOwnCodes") {
    const auto& bytes = catHeadMrm();
    const auto spans = framing(bytes); // HEAD name BASE CKPT SEGM… MEND
    REQUIRE(spans.size() >= 6);
    REQUIRE(spans.back().type == kMend);
    const std::size_t ends[] = {spans[0].end(), spans[spans.size() - 2].end()};
    // Version 1 is the superseded pre-release format (§3, §18); 0 and above 2 are unknown.
    for (std::uint32_t version : {0u, 1u, kFormatVersion + 1, 0xFFFFFFFFu}) {
        CAPTURE(version);
        auto v = bytes;
        putU32(v, 8, version);
        CHECK(readAndDecode(v).code == StatusCode::UnsupportedVersion);
    }
    // A stored CRC changed, in HEAD and in the last SEGM: the chunk is whole, so it is a
    // mismatch, not a prefix that stops before it.
    for (std::size_t end : ends) {
        CAPTURE(end);
        auto c = bytes;
        c[end - 1] ^= 0x40;
        CHECK(readAndDecode(c).code == StatusCode::ChecksumMismatch);
    }
    // Both at once: the version is checked first.
    auto both = bytes;
    putU32(both, 8, kFormatVersion + 1);
    both[ends[0] - 1] ^= 0x40;
    CHECK(readAndDecode(both).code == StatusCode::UnsupportedVersion);
    CHECK(StatusCode::ChecksumMismatch != StatusCode::Invalid);
    CHECK(StatusCode::UnsupportedVersion != StatusCode::Invalid);
}

TEST_CASE("theDecodersFaceLimitIsHonouredOnARealFile") {
    const auto& bytes = catHeadMrm();
    MrmFile file;
    REQUIRE(readMrm(bytes.data(), bytes.size(), file).ok());
    // Synthesis of the complete file needs its hierarchy K^L, r·4^L faces (codec/decode/Decoder.h),
    // however few faces the adaptive output has.
    decode::LodDecoder decoder;
    REQUIRE(decoder.prepare(file, {}).ok());
    const std::uint64_t needed = std::uint64_t(file.header.baseFaceCount) << (2 * decoder.level());
    REQUIRE(decoder.triangleCount() < needed);
    decode::DecodeOptions options;
    options.maxFaces = needed - 1;
    CHECK(decoder.prepare(file, {}, options).code == StatusCode::LimitExceeded);
    CHECK(decoder.vertexCount() == 0);
    options.maxFaces = needed;
    CHECK(decoder.prepare(file, {}, options).ok());
    ReadOptions tight; // the reader's own bound: a segment of level j needs E_j ≤ 3·maxFaces
    tight.maxFaces = file.header.baseFaceCount;
    MrmFile limited;
    CHECK(readMrm(bytes.data(), bytes.size(), limited, tight).code == StatusCode::LimitExceeded);
}
