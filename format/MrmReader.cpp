// The .mrm reader: chunk framing and order (§3), each chunk's fields (§4-§8) and the checks of
// §13 that need no level beyond K⁰. Structure: one pass over the chunks with a stage that
// says which critical chunk comes next; a chunk that runs past the data ends the pass, and
// whether that is a prefix (Ok) or Truncated depends on whether CKPT was read. The pass can
// resume where it stopped when more bytes arrive: readMrm and MrmStreamReader are the same
// reader, given all bytes at once or as they come.
#include "format/MrmReader.h"

#include "format/BaseComplexCoding.h"
#include "format/BaseEdges.h"
#include "format/ByteIO.h"
#include "format/ChunkLayout.h"
#include "format/CoefficientCoding.h"
#include "format/Crc32.h"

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

// The smallest CKPT records (§6): checkpoint 0's bound, and five one-byte varints and a bound.
constexpr std::size_t kFirstCheckpointSize = 4;
constexpr std::size_t kMinCheckpointSize = 9;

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
    Status checkExtent(const ChunkType& type, std::uint64_t chunkEnd) const;
    Status parseHead(const std::uint8_t* p, std::size_t n);
    Status parseBase(const std::uint8_t* p, std::size_t n);
    Status parseCkpt(const std::uint8_t* p, std::size_t n, std::uint64_t chunkEnd);
    Status parseSegm(const std::uint8_t* p, std::size_t n);
    Status parseName(const std::uint8_t* p, std::size_t n);
    Status closeLevelRun();
    std::string at() const { return " (chunk at offset " + std::to_string(pos_) + ")"; }

    const std::uint8_t* data_ = nullptr; // byte base_ of the stream
    std::uint64_t base_ = 0;
    std::uint64_t size_ = 0; // the end of the bytes received, a stream offset
    bool preambleRead_ = false;
    MrmFile& out_;
    const ReadOptions& options_;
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
        // Version 1 was a pre-release format that no published file uses (§18).
        if (version != kFormatVersion)
            return Status::failure(StatusCode::UnsupportedVersion,
                                   "format version " + std::to_string(version) +
                                       "; this decoder reads version " + std::to_string(kFormatVersion));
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
    const std::uint8_t* h = data_ + (pos_ - base_);
    const std::uint64_t available = size_ - pos_;
    if (available < 5) { // the chunk header itself is cut off: nothing to check yet
        stop = true;
        return Status::success();
    }
    const ChunkType type = {h[0], h[1], h[2], h[3]};
    const std::size_t lengthBytes = std::size_t(std::min<std::uint64_t>(available - 4, 5));
    ByteReader lengthField(h + 4, lengthBytes);
    std::uint32_t length32;
    if (!lengthField.varint(length32)) {
        bool continues = lengthBytes < 5; // every byte present has its continuation bit set
        for (std::size_t i = 0; i < lengthBytes; ++i) continues = continues && (h[4 + i] & 0x80u);
        if (continues) { // the length's later bytes have not arrived
            stop = true;
            return Status::success();
        }
        return invalid("chunk '" + typeName(type) + "' length: " + lengthField.error() + at());
    }
    const std::uint64_t length = length32;
    if (length > kMaxChunkPayload)
        return Status::failure(StatusCode::LimitExceeded, "chunk '" + typeName(type) + "' has a payload of " +
                                                              std::to_string(length) + " bytes" + at());
    const std::size_t headerSize = 4 + lengthField.position();
    const std::uint64_t chunkEnd = pos_ + headerSize + length + 4;
    const bool present = chunkEnd <= size_;
    const std::uint8_t* payload = h + headerSize;
    // A chunk that is all there is checked before anything is read from it: corruption shows
    // as a checksum mismatch, not as whatever rule the damaged bytes happen to break.
    if (present) {
        const std::uint32_t stored = loadU32(payload + length);
        const std::uint32_t actual = crc32(payload, std::size_t(length), crc32(h, 4));
        if (stored != actual)
            return Status::failure(StatusCode::ChecksumMismatch,
                                   "chunk '" + typeName(type) + "' at offset " + std::to_string(pos_) +
                                       ": CRC-32 " + hex32(actual) + ", stored " + hex32(stored));
    }
    if (!isChunkTypeValid(type))
        return invalid("chunk type '" + typeName(type) + "' is not four letters" + at());
    if (Status s = checkExtent(type, chunkEnd); !s.ok()) return s;
    if (!present) { // a prefix: what it reached is decided by the stage
        stop = true;
        return Status::success();
    }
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
    out_.chunks.push_back({typeName(type), pos_, chunkEnd - pos_});
    pos_ = chunkEnd;
    return s;
}

// The rules a chunk header alone decides, applied even when its payload is cut off: a real
// prefix always passes them, so a damaged header never passes for a prefix. After CKPT the
// table says where every SEGM chunk ends, which pins the lengths of all later chunks.
Status Reader::checkExtent(const ChunkType& type, std::uint64_t chunkEnd) const {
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
    if (type == kSegm) {
        const std::uint64_t expectedEnd = out_.checkpoints[out_.segments.size() + 1].endOffset;
        if (chunkEnd != expectedEnd)
            return invalid("segment " + std::to_string(out_.segments.size() + 1) + " ends at " +
                           std::to_string(chunkEnd) + ", the checkpoint table says " +
                           std::to_string(expectedEnd) + at());
    }
    if (type == kMend && chunkEnd - pos_ != kMinChunkSize) return invalid("MEND payload is not empty" + at());
    return Status::success();
}

Status Reader::parseHead(const std::uint8_t* p, std::size_t n) {
    Header& h = out_.header;
    ByteReader r(p, n);
    auto cut = [&](const char* field) {
        return invalid(std::string("HEAD.") + field + ": " + r.error() + at());
    };
    std::uint8_t wavelet = 0, levels = 0;
    if (!r.u8(wavelet) || !r.u8(levels)) return cut("wavelet/levels");
    if (wavelet > 1) return invalid("HEAD.wavelet " + std::to_string(wavelet) + " is neither 0 nor 1");
    if (levels > kMaxLevels) return invalid("HEAD.levels " + std::to_string(levels) + " exceeds 15");
    h.wavelet = Wavelet(wavelet);
    h.levels = levels;
    if (!r.varint(h.baseVertexCount)) return cut("baseVertexCount");
    if (!r.varint(h.baseFaceCount)) return cut("baseFaceCount");
    if (!r.varint(h.segmentCount)) return cut("segmentCount");
    if (h.baseVertexCount < 3 || h.baseVertexCount > kMaxBaseVertices)
        return invalid("HEAD.baseVertexCount " + std::to_string(h.baseVertexCount) + " is outside 3..2^24");
    if (h.baseFaceCount < 1 || h.baseFaceCount > kMaxBaseFaces)
        return invalid("HEAD.baseFaceCount " + std::to_string(h.baseFaceCount) + " is outside 1..2^24");
    if (h.segmentCount < std::uint32_t(levels) || h.segmentCount > kMaxSegments)
        return invalid("HEAD.segmentCount " + std::to_string(h.segmentCount) + " is outside J..2^16");
    float f[8];
    for (float& v : f)
        if (!r.f32(v)) return cut("box/epsilon");
    for (int c = 0; c < 3; ++c) h.boxMin[c] = f[c], h.boxMax[c] = f[3 + c];
    h.epsilon1 = f[6];
    h.epsilon2 = f[7];
    for (double& v : h.origin)
        if (!r.f64(v)) return cut("origin");
    if (!r.f64(h.baseStep)) return cut("baseStep");
    h.levelStep.resize(levels);
    for (double& v : h.levelStep) {
        std::uint8_t flag;
        if (!r.u8(flag)) return cut("levelStep");
        if (flag > 1)
            return invalid("HEAD.levelStep flag " + std::to_string(flag) + " is neither 0 nor 1" + at());
        if (flag == 0)
            v = h.baseStep;
        else if (!r.f64(v))
            return cut("levelStep");
    }
    if (!r.atEnd()) return invalid("HEAD has trailing bytes" + at());
    if (!finiteAll(h.boxMin) || !finiteAll(h.boxMax) || !finiteAll(h.origin) || !std::isfinite(h.epsilon1) ||
        !std::isfinite(h.epsilon2) || !std::isfinite(h.baseStep))
        return invalid("HEAD has a non-finite field");
    for (int c = 0; c < 3; ++c)
        if (!(h.boxMin[c] <= h.boxMax[c])) return invalid("HEAD.boxMin exceeds boxMax");
    if (!(h.epsilon1 >= 0) || !(h.epsilon2 >= 0)) return invalid("HEAD.epsilon1 or epsilon2 is negative");
    if (!(h.baseStep > 0)) return invalid("HEAD.baseStep is not positive");
    for (double s : h.levelStep)
        if (!std::isfinite(s) || !(s > 0)) return invalid("a HEAD.levelStep is not finite and positive");
    return Status::success();
}

Status Reader::parseBase(const std::uint8_t* p, std::size_t n) {
    const std::uint32_t m = out_.header.baseVertexCount, r = out_.header.baseFaceCount;
    // decodeBaseComplex grows its memory with what it has decoded, never with m and r alone.
    // The code keeps the status kind: an allocation refused inside is LimitExceeded, not Invalid.
    if (Status s = decodeBaseComplex(p, n, m, r, out_.base); !s.ok())
        return Status::failure(s.code, s.message + at());
    EdgeTable edges;
    if (Status s = buildBaseEdges(out_.base.faces, m, edges); !s.ok())
        return invalid("BASE: " + s.message + at());
    edgesPerLevel_ = edgeCountsPerLevel(edges.endpoints.size(), r, out_.header.levels);
    out_.header.componentCount = countBaseComponents(out_.base);
    return Status::success();
}

Status Reader::parseCkpt(const std::uint8_t* p, std::size_t n, std::uint64_t chunkEnd) {
    Header& h = out_.header;
    const std::size_t count = std::size_t(h.segmentCount) + 1;
    if (n < kFirstCheckpointSize + kMinCheckpointSize * (count - 1))
        return invalid("CKPT payload of " + std::to_string(n) + " bytes cannot hold " +
                       std::to_string(count) + " checkpoints" + at());
    out_.checkpoints.resize(count); // justified by the payload's size just checked
    ByteReader r(p, n);
    bool levelSeen[kMaxLevels] = {};
    for (std::size_t k = 0; k < count; ++k) {
        Checkpoint& c = out_.checkpoints[k];
        const std::string which = "checkpoint " + std::to_string(k);
        auto cut = [&](const char* field) { return invalid(which + ": " + field + ": " + r.error() + at()); };
        float bound;
        if (k == 0) {
            if (!r.f32(bound)) return cut("errorBound");
            c = Checkpoint{chunkEnd, 0, h.baseFaceCount, h.baseVertexCount, kNoLevel, bound};
        } else {
            const Checkpoint& prev = out_.checkpoints[k - 1];
            std::uint32_t levelIncrease, coefficients, segmentBytes;
            std::uint64_t facesIncrease, verticesIncrease;
            if (!r.varint(levelIncrease)) return cut("levelIncrease");
            if (!r.varint(coefficients)) return cut("count");
            if (!r.varint(segmentBytes)) return cut("segmentBytes");
            if (!r.varint64(facesIncrease)) return cut("facesIncrease");
            if (!r.varint64(verticesIncrease)) return cut("verticesIncrease");
            if (!r.f32(bound)) return cut("errorBound");
            const std::uint64_t level = (k == 1 ? 0 : prev.level) + std::uint64_t(levelIncrease);
            if (level >= std::uint64_t(h.levels))
                return invalid(which + ": level " + std::to_string(level) + " is not below J" + at());
            if (coefficients > edgesPerLevel_[level])
                return invalid(which + ": more coefficients than level " + std::to_string(level) +
                               " has edges" + at());
            if (segmentBytes < kMinSegmentChunk)
                return invalid(which + ": segmentBytes " + std::to_string(segmentBytes) +
                               " is smaller than any SEGM chunk" + at());
            if (facesIncrease > ~std::uint64_t(0) - prev.faces ||
                verticesIncrease > ~std::uint64_t(0) - prev.vertices)
                return invalid(which + ": faces or vertices beyond 64 bits" + at());
            c.level = std::uint8_t(level);
            c.coefficients = prev.coefficients + coefficients;
            c.endOffset = prev.endOffset + segmentBytes; // < 2^16 · 2^32: no wrap
            c.faces = prev.faces + facesIncrease;
            c.vertices = prev.vertices + verticesIncrease;
            levelSeen[level] = true;
        }
        if (!std::isfinite(bound) || !(bound >= 0))
            return invalid(which + ": errorBound is not finite and non-negative" + at());
        c.errorBound = bound;
    }
    if (!r.atEnd()) return invalid("CKPT has trailing bytes" + at());
    for (int j = 0; j < h.levels; ++j)
        if (!levelSeen[j]) return invalid("no segment of level " + std::to_string(j) + at());
    h.coefficientCount = out_.checkpoints.back().coefficients;
    return Status::success();
}

Status Reader::parseSegm(const std::uint8_t* p, std::size_t n) {
    const std::size_t k = out_.segments.size() + 1;
    const Checkpoint& c = out_.checkpoints[k];
    const std::string which = "segment " + std::to_string(k);
    const std::uint8_t level = c.level;
    const std::uint64_t count = c.coefficients - out_.checkpoints[k - 1].coefficients;
    const std::uint64_t edgeCount = edgesPerLevel_[level];
    const std::uint64_t maxEdges = options_.maxFaces > std::numeric_limits<std::uint64_t>::max() / 3
                                       ? std::numeric_limits<std::uint64_t>::max()
                                       : 3 * options_.maxFaces;
    if (edgeCount > maxEdges)
        return Status::failure(StatusCode::LimitExceeded, which + ": level " + std::to_string(level) +
                                                              " has " + std::to_string(edgeCount) +
                                                              " edges, beyond the face limit" + at());
    if (edgeCount > std::uint64_t(std::numeric_limits<std::uint32_t>::max()) + 1)
        return Status::failure(StatusCode::LimitExceeded, which + ": edge indices beyond 32 bits" + at());
    if (!out_.segments.empty() && out_.segments.back().level != level) {
        if (Status s = closeLevelRun(); !s.ok()) return s;
        levelRunStart_ = out_.segments.size();
    }
    Segment seg;
    seg.level = level;
    // The code keeps the status kind: an allocation refused inside is LimitExceeded, not Invalid.
    if (Status s = decodeSegment(p, n, std::uint32_t(count), edgeCount, seg); !s.ok())
        return Status::failure(s.code, which + ": " + s.message + at());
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
