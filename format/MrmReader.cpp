// The .mrm reader: chunk framing and order (§3), each chunk's fields (§4-§8) and the checks of
// §13 that need no level beyond K⁰. Structure: one pass over the chunks with a stage that
// says which critical chunk comes next; a chunk that runs past the data ends the pass, and
// whether that is a prefix (Ok) or Truncated depends on whether CKPT was read. The pass can
// resume where it stopped when more bytes arrive: readMrm and MrmStreamReader are the same
// reader, given all bytes at once or as they come.
#include "format/MrmReader.h"

#include "format/BaseEdges.h"
#include "format/ByteIO.h"
#include "format/ChunkLayout.h"
#include "format/Crc32.h"

#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>

namespace mrmesh::format {

namespace {

// A zstd block regenerates at most 128 KiB and takes at least 4 bytes (an RLE block: 3-byte
// header, 1 byte), so no frame of n bytes holds more than 32768·n bytes of content. Checking
// the declared content size against it refuses a tiny frame that claims gigabytes before
// anything is allocated for it; no valid frame is refused.
constexpr std::uint64_t kMaxZstdExpansion = 32768;

Status invalid(std::string message) {
    return Status::failure(StatusCode::Invalid, std::move(message));
}

std::string typeName(const ChunkType& t) {
    std::string s;
    for (std::uint8_t c : t) {
        if (c >= 0x20 && c < 0x7F) {
            s += char(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", unsigned(c));
            s += buf;
        }
    }
    return s;
}

std::string hex32(std::uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%08X", unsigned(v));
    return buf;
}

bool finiteAll(const std::array<double, 3>& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

struct DCtxDeleter {
    void operator()(ZSTD_DCtx* c) const { ZSTD_freeDCtx(c); }
};

enum class Stage { Head, Base, Ckpt, Segm, Mend, Done };

class Reader {
  public:
    Reader(MrmFile& out, const ReadOptions& options) : out_(out), options_(options) {}

    // Parses every chunk that bytes [base, base + size) of the stream complete; data holds
    // those bytes, and base must be position() (nothing before it is needed again).
    Status advance(const std::uint8_t* data, std::uint64_t base, std::size_t size);
    // The stream ended where the last advance() ended.
    Status finish() const;
    std::uint64_t position() const { return pos_; }

  private:
    Status readChunk(bool& stop);
    Status checkExtent(const ChunkType& type, std::uint64_t length, std::uint64_t chunkEnd) const;
    Status parseHead(const std::uint8_t* p, std::size_t n);
    Status parseBase(const std::uint8_t* p, std::size_t n);
    Status parseCkpt(const std::uint8_t* p, std::size_t n, std::uint64_t chunkEnd);
    Status parseSegm(const std::uint8_t* p, std::size_t n);
    Status parseName(const std::uint8_t* p, std::size_t n);
    Status decompress(const std::uint8_t* p, std::size_t n, std::uint64_t minContent, std::uint64_t cap,
                      const char* what);
    Status closeLevelRun();
    std::string at() const { return " (chunk at offset " + std::to_string(pos_) + ")"; }

    const std::uint8_t* data_ = nullptr; // byte base_ of the stream
    std::uint64_t base_ = 0;
    std::uint64_t size_ = 0; // the end of the bytes received, a stream offset
    bool preambleRead_ = false;
    MrmFile& out_;
    const ReadOptions& options_;
    std::unique_ptr<ZSTD_DCtx, DCtxDeleter> dctx_;
    Vector<std::uint8_t> content_;             // decompressed frame, reused across chunks
    std::vector<std::uint64_t> edgesPerLevel_; // E_j
    Stage stage_ = Stage::Head;
    std::uint64_t pos_ = 0;
    bool sawName_ = false;
    std::size_t levelRunStart_ = 0; // first segment of the current level: levels come in runs
};

Status Reader::advance(const std::uint8_t* data, std::uint64_t base, std::size_t size) {
    data_ = data;
    base_ = base;
    size_ = base + size;
    if (!preambleRead_) { // base is 0 until the preamble is read
        const std::size_t sigBytes = std::size_t(std::min<std::uint64_t>(size_, kSignature.size()));
        if (!std::equal(data_, data_ + sigBytes, kSignature.begin()))
            return Status::failure(StatusCode::BadSignature, "not an .mrm stream (signature differs)");
        if (size_ < kPreambleSize) return Status::success();
        const std::uint32_t version = loadU32(data_ + 8);
        if (version == 0 || version > kFormatVersion)
            return Status::failure(StatusCode::UnsupportedVersion,
                                   "format version " + std::to_string(version) +
                                       "; this decoder reads 1 to " + std::to_string(kFormatVersion));
        pos_ = kPreambleSize;
        preambleRead_ = true;
    }
    const std::size_t segmentsBefore = out_.segments.size();
    for (bool stop = false; !stop;)
        if (Status s = readChunk(stop); !s.ok()) return s;
    // The segments of the current level received so far must not repeat an edge either.
    if (out_.segments.size() != segmentsBefore)
        if (Status s = closeLevelRun(); !s.ok()) return s;
    out_.complete = stage_ == Stage::Done;
    out_.reachedCheckpoint = std::uint32_t(out_.segments.size());
    return Status::success();
}

Status Reader::finish() const {
    if (!preambleRead_)
        return Status::failure(StatusCode::Truncated, "data ends inside the signature or version");
    if (stage_ == Stage::Head || stage_ == Stage::Base || stage_ == Stage::Ckpt)
        return Status::failure(StatusCode::Truncated, "data ends at offset " + std::to_string(size_) +
                                                          " before the checkpoint table is complete");
    return Status::success();
}

// One chunk at pos_. Sets stop at the end of the data or of a prefix.
Status Reader::readChunk(bool& stop) {
    if (pos_ == size_) {
        stop = true;
        return Status::success();
    }
    if (stage_ == Stage::Done) return invalid("data follows MEND at offset " + std::to_string(pos_));
    if (size_ - pos_ < 8) { // the chunk header itself is cut off: nothing to check yet
        stop = true;
        return Status::success();
    }
    const std::uint8_t* h = data_ + (pos_ - base_);
    const ChunkType type = {h[0], h[1], h[2], h[3]};
    const std::uint64_t length = loadU32(h + 4);
    if (length > kMaxChunkPayload)
        return Status::failure(StatusCode::LimitExceeded, "chunk '" + typeName(type) + "' has a payload of " +
                                                              std::to_string(length) + " bytes" + at());
    const std::uint64_t chunkEnd = pos_ + kChunkOverhead + length;
    const bool present = chunkEnd <= size_;
    // A chunk that is all there is checked before anything is read from it: corruption shows
    // as a checksum mismatch, not as whatever rule the damaged bytes happen to break.
    if (present) {
        const std::uint32_t stored = loadU32(h + 8 + length);
        const std::uint32_t actual = crc32(h + 8, std::size_t(length), crc32(h, 4));
        if (stored != actual)
            return Status::failure(StatusCode::ChecksumMismatch,
                                   "chunk '" + typeName(type) + "' at offset " + std::to_string(pos_) +
                                       ": CRC-32 " + hex32(actual) + ", stored " + hex32(stored));
    }
    if (!isChunkTypeValid(type))
        return invalid("chunk type '" + typeName(type) + "' is not four letters" + at());
    if (Status s = checkExtent(type, length, chunkEnd); !s.ok()) return s;
    if (!present) { // a prefix: what it reached is decided by the stage
        stop = true;
        return Status::success();
    }
    const std::uint8_t* payload = h + 8;
    const std::size_t n = std::size_t(length);
    Status s;
    if (!isCritical(type)) {
        if (type == kName) s = parseName(payload, n);
    } else if (type == kHead) {
        s = parseHead(payload, n);
        stage_ = Stage::Base;
    } else if (type == kBase) {
        s = parseBase(payload, n);
        stage_ = Stage::Ckpt;
    } else if (type == kCkpt) {
        s = parseCkpt(payload, n, chunkEnd);
        stage_ = out_.header.segmentCount == 0 ? Stage::Mend : Stage::Segm;
    } else if (type == kSegm) {
        s = parseSegm(payload, n);
        if (out_.segments.size() == out_.header.segmentCount) stage_ = Stage::Mend;
    } else { // MEND: checkExtent has seen that it is expected and empty
        stage_ = Stage::Done;
    }
    out_.chunks.push_back({typeName(type), pos_, kChunkOverhead + length});
    pos_ = chunkEnd;
    return s;
}

// The rules a chunk header alone decides, applied even when its payload is cut off: a real
// prefix always passes them, so a damaged header never passes for a prefix. After CKPT the
// table says where every SEGM chunk ends, which pins the lengths of all later chunks.
Status Reader::checkExtent(const ChunkType& type, std::uint64_t length, std::uint64_t chunkEnd) const {
    const std::string name = "chunk '" + typeName(type) + "'";
    if (!isCritical(type)) {
        if (stage_ == Stage::Head) return invalid("ancillary " + name + " before HEAD" + at());
        if (stage_ == Stage::Segm &&
            chunkEnd + kMinSegmentChunk > out_.checkpoints[out_.segments.size() + 1].endOffset)
            return invalid("ancillary " + name + " ends past where the checkpoint table lets segment " +
                           std::to_string(out_.segments.size() + 1) + " begin" + at());
        return Status::success();
    }
    static constexpr ChunkType kOrder[] = {kHead, kBase, kCkpt, kSegm, kMend};
    if (std::find(std::begin(kOrder), std::end(kOrder), type) == std::end(kOrder))
        return Status::failure(StatusCode::UnsupportedChunk, "unknown critical " + name + at());
    const ChunkType expected = kOrder[int(stage_)];
    if (type != expected)
        return invalid(name + " where '" + typeName(expected) + "' must come" +
                       (stage_ == Stage::Segm ? " (segment " + std::to_string(out_.segments.size() + 1) +
                                                    " of " + std::to_string(out_.header.segmentCount) + ")"
                                              : std::string()) +
                       at());
    if (type == kCkpt && length != kCheckpointSize * (std::uint64_t(out_.header.segmentCount) + 1))
        return invalid("CKPT payload is " + std::to_string(length) +
                       " bytes, not 41·(S + 1) for S = " + std::to_string(out_.header.segmentCount) + at());
    if (type == kSegm) {
        const std::uint64_t expectedEnd = out_.checkpoints[out_.segments.size() + 1].endOffset;
        if (chunkEnd != expectedEnd)
            return invalid("segment " + std::to_string(out_.segments.size() + 1) + " ends at " +
                           std::to_string(chunkEnd) + ", the checkpoint table says " +
                           std::to_string(expectedEnd) + at());
    }
    if (type == kMend && length != 0) return invalid("MEND payload is not empty" + at());
    return Status::success();
}

Status Reader::parseHead(const std::uint8_t* p, std::size_t n) {
    Header& h = out_.header;
    if (n < kHeadFixedSize) return invalid("HEAD payload of " + std::to_string(n) + " bytes is too short");
    ByteReader r(p, n);
    std::uint8_t wavelet = 0, levels = 0;
    std::uint16_t reserved = 0;
    r.u8(wavelet), r.u8(levels), r.u16(reserved);
    if (wavelet > 1) return invalid("HEAD.wavelet " + std::to_string(wavelet) + " is neither 0 nor 1");
    if (levels > kMaxLevels) return invalid("HEAD.levels " + std::to_string(levels) + " exceeds 15");
    if (reserved != 0) return invalid("HEAD.reserved is not 0");
    if (n != kHeadFixedSize + 8 * std::size_t(levels))
        return invalid("HEAD payload is " + std::to_string(n) +
                       " bytes, not 124 + 8J for J = " + std::to_string(levels));
    h.wavelet = Wavelet(wavelet);
    h.levels = levels;
    r.u32(h.baseVertexCount), r.u32(h.baseFaceCount), r.u32(h.componentCount), r.u32(h.segmentCount);
    r.u64(h.coefficientCount);
    for (double& v : h.boxMin) r.f64(v);
    for (double& v : h.boxMax) r.f64(v);
    r.f64(h.epsilon1), r.f64(h.epsilon2);
    for (double& v : h.origin) r.f64(v);
    r.f64(h.baseStep);
    h.levelStep.resize(levels);
    for (double& v : h.levelStep) r.f64(v); // the length check above guarantees every read

    if (h.baseVertexCount < 3 || h.baseVertexCount > kMaxBaseVertices)
        return invalid("HEAD.baseVertexCount " + std::to_string(h.baseVertexCount) + " is outside 3..2^24");
    if (h.baseFaceCount < 1 || h.baseFaceCount > kMaxBaseFaces)
        return invalid("HEAD.baseFaceCount " + std::to_string(h.baseFaceCount) + " is outside 1..2^24");
    if (h.segmentCount < std::uint32_t(levels) || h.segmentCount > kMaxSegments)
        return invalid("HEAD.segmentCount " + std::to_string(h.segmentCount) + " is outside J..2^16");
    if (!finiteAll(h.boxMin) || !finiteAll(h.boxMax) || !finiteAll(h.origin) || !std::isfinite(h.epsilon1) ||
        !std::isfinite(h.epsilon2) || !std::isfinite(h.baseStep))
        return invalid("HEAD has a non-finite f64");
    for (int c = 0; c < 3; ++c)
        if (!(h.boxMin[c] <= h.boxMax[c])) return invalid("HEAD.boxMin exceeds boxMax");
    if (!(h.epsilon1 >= 0) || !(h.epsilon2 >= 0)) return invalid("HEAD.epsilon1 or epsilon2 is negative");
    if (!(h.baseStep > 0)) return invalid("HEAD.baseStep is not positive");
    for (double s : h.levelStep)
        if (!std::isfinite(s) || !(s > 0)) return invalid("a HEAD.levelStep is not finite and positive");
    return Status::success();
}

// One zstd frame filling [p, p + n) into content_, with the §13 checks made before the
// content buffer is sized: content size present, within cap, at least what the fields need.
Status Reader::decompress(const std::uint8_t* p, std::size_t n, std::uint64_t minContent, std::uint64_t cap,
                          const char* what) {
    const std::string where = std::string(what) + at();
    if (n < 4 || loadU32(p) != ZSTD_MAGICNUMBER) return invalid("no zstd frame in " + where);
    const unsigned long long contentSize = ZSTD_getFrameContentSize(p, n);
    if (contentSize == ZSTD_CONTENTSIZE_ERROR) return invalid("malformed zstd frame header in " + where);
    if (contentSize == ZSTD_CONTENTSIZE_UNKNOWN)
        return invalid("zstd frame without content size in " + where);
    const std::size_t frameSize = ZSTD_findFrameCompressedSize(p, n);
    if (ZSTD_isError(frameSize))
        return invalid(std::string("malformed zstd frame in ") + where + ": " + ZSTD_getErrorName(frameSize));
    if (frameSize != n) return invalid("bytes follow the zstd frame in " + where);
    if (contentSize > cap)
        return invalid("zstd content of " + std::to_string(contentSize) + " bytes exceeds the cap of " +
                       std::to_string(cap) + " in " + where);
    if (contentSize < minContent)
        return invalid("zstd content of " + std::to_string(contentSize) + " bytes cannot hold the " +
                       std::to_string(minContent) + " varints of " + where);
    if (contentSize / kMaxZstdExpansion > n)
        return invalid("zstd frame of " + std::to_string(n) + " bytes claims " + std::to_string(contentSize) +
                       " bytes of content in " + where);
    if (!dctx_) {
        dctx_.reset(ZSTD_createDCtx());
        if (!dctx_) return Status::failure(StatusCode::LimitExceeded, "cannot allocate a zstd context");
    }
    content_.resize(std::size_t(contentSize));
    const std::size_t got = ZSTD_decompressDCtx(dctx_.get(), content_.data(), content_.size(), p, n);
    if (ZSTD_isError(got)) return invalid(std::string("zstd: ") + ZSTD_getErrorName(got) + " in " + where);
    if (got != contentSize) return invalid("zstd content shorter than its declared size in " + where);
    return Status::success();
}

Status Reader::parseBase(const std::uint8_t* p, std::size_t n) {
    const std::uint32_t m = out_.header.baseVertexCount, r = out_.header.baseFaceCount;
    const std::uint64_t varints = 3 * std::uint64_t(r) + 3 * std::uint64_t(m);
    if (Status s = decompress(p, n, varints, baseContentCap(m, r), "BASE"); !s.ok()) return s;
    ByteReader in(content_.data(), content_.size());
    auto bad = [&](const char* field) {
        return invalid(std::string("BASE.") + field + ": " + in.error() + " at content byte " +
                       std::to_string(in.position()) + at());
    };
    BaseComplexChunk& base = out_.base;
    base.faces.resize(r); // justified: the content holds at least 3r + 3m bytes
    for (auto& f : base.faces)
        for (std::uint32_t& c : f) {
            if (!in.varint(c)) return bad("faces");
            if (c >= m)
                return invalid("BASE face corner " + std::to_string(c) +
                               " is not below m = " + std::to_string(m) + at());
        }
    base.positions.resize(m);
    std::array<std::int64_t, 3> q{};
    for (auto& pos : base.positions)
        for (int c = 0; c < 3; ++c) {
            std::int32_t delta;
            if (!in.svarint(delta)) return bad("positions");
            q[c] += delta;
            if (q[c] < std::numeric_limits<std::int32_t>::min() ||
                q[c] > std::numeric_limits<std::int32_t>::max())
                return invalid("BASE position leaves int32 when delta decoded" + at());
            pos[c] = std::int32_t(q[c]);
        }
    if (!in.atEnd()) return invalid("BASE content has trailing bytes" + at());
    EdgeTable edges;
    if (Status s = buildBaseEdges(base.faces, m, edges); !s.ok()) return invalid("BASE: " + s.message + at());
    edgesPerLevel_ = edgeCountsPerLevel(edges.endpoints.size(), r, out_.header.levels);
    return Status::success();
}

Status Reader::parseCkpt(const std::uint8_t* p, std::size_t n, std::uint64_t chunkEnd) {
    const Header& h = out_.header;
    const std::size_t count = std::size_t(h.segmentCount) + 1; // checkExtent matched n to it
    out_.checkpoints.resize(count);
    ByteReader r(p, n);
    bool levelSeen[kMaxLevels] = {};
    for (std::size_t k = 0; k < count; ++k) {
        Checkpoint& c = out_.checkpoints[k];
        r.u64(c.endOffset), r.u64(c.coefficients), r.u64(c.faces), r.u64(c.vertices), r.u8(c.level);
        r.f64(c.errorBound);
        const std::string which = "checkpoint " + std::to_string(k);
        if (!std::isfinite(c.errorBound) || !(c.errorBound >= 0))
            return invalid(which + ": errorBound is not finite and non-negative" + at());
        if (k == 0) {
            if (c.endOffset != chunkEnd)
                return invalid(which + ": endOffset " + std::to_string(c.endOffset) +
                               " is not the end of CKPT, " + std::to_string(chunkEnd) + at());
            if (c.coefficients != 0 || c.level != kNoLevel)
                return invalid(which + ": coefficients must be 0 and level 255" + at());
            if (c.faces != h.baseFaceCount || c.vertices != h.baseVertexCount)
                return invalid(which + ": faces and vertices must be those of K0" + at());
            continue;
        }
        const Checkpoint& prev = out_.checkpoints[k - 1];
        if (c.endOffset <= prev.endOffset || c.endOffset - prev.endOffset < kMinSegmentChunk)
            return invalid(which + ": endOffset leaves no room for a SEGM chunk after checkpoint " +
                           std::to_string(k - 1) + at());
        if (c.coefficients < prev.coefficients) return invalid(which + ": coefficients decrease" + at());
        if (c.level >= h.levels)
            return invalid(which + ": level " + std::to_string(c.level) + " is not below J" + at());
        if (k >= 2 && c.level < prev.level) return invalid(which + ": level decreases" + at());
        if (c.coefficients - prev.coefficients > edgesPerLevel_[c.level])
            return invalid(which + ": more coefficients than level " + std::to_string(c.level) +
                           " has edges" + at());
        levelSeen[c.level] = true;
    }
    if (out_.checkpoints.back().coefficients != h.coefficientCount)
        return invalid("the last checkpoint's coefficients differ from HEAD.coefficientCount" + at());
    for (int j = 0; j < h.levels; ++j)
        if (!levelSeen[j]) return invalid("no segment of level " + std::to_string(j) + at());
    return Status::success();
}

Status Reader::parseSegm(const std::uint8_t* p, std::size_t n) {
    const std::size_t k = out_.segments.size() + 1;
    const Checkpoint& c = out_.checkpoints[k];
    const std::string which = "segment " + std::to_string(k);
    if (n < kSegmentFixedSize) return invalid(which + ": payload shorter than 5 bytes" + at());
    const std::uint8_t level = p[0];
    const std::uint32_t count = loadU32(p + 1);
    if (level != c.level)
        return invalid(which + ": level " + std::to_string(level) + ", the checkpoint table says " +
                       std::to_string(c.level) + at());
    if (count != c.coefficients - out_.checkpoints[k - 1].coefficients)
        return invalid(which + ": count " + std::to_string(count) + " disagrees with the checkpoint table" +
                       at());
    const std::uint64_t edgeCount = edgesPerLevel_[level];
    const std::uint64_t maxEdges = options_.maxFaces > std::numeric_limits<std::uint64_t>::max() / 3
                                       ? std::numeric_limits<std::uint64_t>::max()
                                       : 3 * options_.maxFaces;
    if (edgeCount > maxEdges)
        return Status::failure(StatusCode::LimitExceeded, which + ": level " + std::to_string(level) +
                                                              " has " + std::to_string(edgeCount) +
                                                              " edges, beyond the face limit" + at());
    if (!out_.segments.empty() && out_.segments.back().level != level) {
        if (Status s = closeLevelRun(); !s.ok()) return s;
        levelRunStart_ = out_.segments.size();
    }
    Segment seg;
    seg.level = level;
    if (count == 0) {
        if (n != kSegmentFixedSize) return invalid(which + ": data present although count is 0" + at());
        out_.segments.push_back(std::move(seg));
        return Status::success();
    }
    if (Status s = decompress(p + kSegmentFixedSize, n - kSegmentFixedSize, 4 * std::uint64_t(count),
                              segmentContentCap(count), "SEGM");
        !s.ok())
        return s;
    ByteReader in(content_.data(), content_.size());
    seg.edges.resize(count); // justified: the content holds at least 4·count bytes
    seg.values.resize(count);
    std::uint64_t edge = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint32_t gap;
        if (!in.varint(gap))
            return invalid(which + ": gaps: " + in.error() + " at content byte " +
                           std::to_string(in.position()) + at());
        edge = i == 0 ? gap : edge + gap + 1;
        if (edge >= edgeCount)
            return invalid(which + ": edge " + std::to_string(edge) + " is not below E_" +
                           std::to_string(level) + " = " + std::to_string(edgeCount) + at());
        if (edge > std::numeric_limits<std::uint32_t>::max())
            return Status::failure(StatusCode::LimitExceeded, which + ": edge index beyond 32 bits" + at());
        seg.edges[i] = std::uint32_t(edge);
    }
    for (int axis = 0; axis < 3; ++axis)
        for (std::uint32_t i = 0; i < count; ++i)
            if (!in.svarint(seg.values[i][axis]))
                return invalid(which + ": values: " + in.error() + " at content byte " +
                               std::to_string(in.position()) + at());
    if (!in.atEnd()) return invalid(which + ": content has trailing bytes" + at());
    out_.segments.push_back(std::move(seg));
    return Status::success();
}

Status Reader::parseName(const std::uint8_t* p, std::size_t n) {
    if (sawName_) return invalid("a second 'name' chunk" + at());
    sawName_ = true;
    if (n > kMaxNameBytes) return invalid("'name' is longer than 1024 bytes" + at());
    if (!isValidUtf8(p, n)) return invalid("'name' is not UTF-8" + at());
    out_.name.assign(reinterpret_cast<const char*>(p), n);
    return Status::success();
}

// Checks the segments read since the level last changed for an edge carried twice.
Status Reader::closeLevelRun() {
    const std::size_t end = out_.segments.size();
    if (end - levelRunStart_ < 2) return Status::success();
    const int level = out_.segments[levelRunStart_].level;
    if (auto e = findRepeatedEdge(out_.segments, levelRunStart_, end, edgesPerLevel_[level]))
        return invalid("edge " + std::to_string(*e) + " of level " + std::to_string(level) +
                       " is in two segments");
    return Status::success();
}

} // namespace

std::optional<std::uint32_t> findRepeatedEdge(const Vector<Segment>& segments, std::size_t first,
                                              std::size_t last, std::uint64_t edgeCount) {
    std::uint64_t total = 0;
    for (std::size_t i = first; i < last; ++i) total += segments[i].edges.size();
    if (edgeCount <= 32 * total) { // a bitmap of E_j bits costs at most the 4 bytes per edge of a copy
        Vector<std::uint64_t> seen(std::size_t((edgeCount + 63) / 64), 0);
        for (std::size_t i = first; i < last; ++i)
            for (std::uint32_t e : segments[i].edges) {
                std::uint64_t& word = seen[e >> 6];
                const std::uint64_t bit = std::uint64_t(1) << (e & 63);
                if (word & bit) return e;
                word |= bit;
            }
        return std::nullopt;
    }
    Vector<std::uint32_t> all;
    all.reserve(std::size_t(total));
    for (std::size_t i = first; i < last; ++i)
        all.insert(all.end(), segments[i].edges.begin(), segments[i].edges.end());
    std::sort(all.begin(), all.end());
    if (auto it = std::adjacent_find(all.begin(), all.end()); it != all.end()) return *it;
    return std::nullopt;
}

Status readMrm(const std::uint8_t* data, std::size_t size, MrmFile& out, const ReadOptions& options) {
    out = MrmFile{};
    if (data == nullptr && size != 0) return Status::failure(StatusCode::BadRequest, "null data");
    const Status status = catchingExceptions("reading", [&] {
        Reader reader(out, options);
        Status s = reader.advance(data, 0, size);
        return s.ok() ? reader.finish() : s;
    });
    if (!status.ok()) out = MrmFile{};
    return status;
}

struct MrmStreamReader::State {
    explicit State(const ReadOptions& o) : options(o), reader(file, options) {}
    ReadOptions options;
    MrmFile file;
    Reader reader;
    Vector<std::uint8_t> pending; // the bytes from reader.position() on
    std::uint64_t received = 0;
    Status status;
};

MrmStreamReader::MrmStreamReader(const ReadOptions& options) : state_(std::make_unique<State>(options)) {}
MrmStreamReader::~MrmStreamReader() = default;
MrmStreamReader::MrmStreamReader(MrmStreamReader&&) noexcept = default;
MrmStreamReader& MrmStreamReader::operator=(MrmStreamReader&&) noexcept = default;

Status MrmStreamReader::feed(const std::uint8_t* data, std::size_t size) {
    State& st = *state_;
    if (!st.status.ok()) return st.status;
    if (data == nullptr && size != 0) return Status::failure(StatusCode::BadRequest, "null data");
    st.status = catchingExceptions("reading", [&] {
        // Bytes that complete no chunk are kept; parsed ones are dropped, so memory is the
        // decoded file plus at most one chunk in flight.
        const std::uint64_t before = st.reader.position();
        Status s;
        if (st.pending.empty()) { // parse straight from the caller's bytes, then keep the rest
            s = st.reader.advance(data, st.received, size);
            const std::uint64_t used = st.reader.position() - before;
            if (s.ok()) st.pending.assign(data + used, data + size);
        } else {
            st.pending.insert(st.pending.end(), data, data + size);
            s = st.reader.advance(st.pending.data(), before, st.pending.size());
            if (s.ok())
                st.pending.erase(st.pending.begin(),
                                 st.pending.begin() + std::ptrdiff_t(st.reader.position() - before));
        }
        st.received += size;
        return s;
    });
    if (!st.status.ok()) st.file = MrmFile{};
    return st.status;
}

Status MrmStreamReader::finish() {
    State& st = *state_;
    if (st.status.ok()) st.status = st.reader.finish();
    if (!st.status.ok()) st.file = MrmFile{};
    return st.status;
}

const MrmFile& MrmStreamReader::file() const {
    return state_->file;
}
std::uint64_t MrmStreamReader::bytesReceived() const {
    return state_->received;
}
const Status& MrmStreamReader::status() const {
    return state_->status;
}
bool MrmStreamReader::tableReady() const {
    return state_->status.ok() &&
           state_->file.checkpoints.size() == std::size_t(state_->file.header.segmentCount) + 1 &&
           !state_->file.checkpoints.empty();
}

} // namespace mrmesh::format
