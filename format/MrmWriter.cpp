// The .mrm writer: validate everything first (spec §4-§8 and the §13 rules), then compress
// the BASE and SEGM frames, whose sizes fix every checkpoint's endOffset, then frame the
// chunks. CKPT has a fixed size, so offsets are known before it is written.
#include "format/MrmWriter.h"

#include "format/BaseEdges.h"
#include "format/ByteIO.h"
#include "format/ChunkLayout.h"
#include "format/Crc32.h"
#include "format/MrmReader.h"

#include <zstd.h>

#include <cmath>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>

namespace mrmesh::format {

namespace {

Status invalid(std::string message) {
    return Status::failure(StatusCode::Invalid, std::move(message));
}

bool finiteAll(const std::array<double, 3>& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

struct CCtxDeleter {
    void operator()(ZSTD_CCtx* c) const { ZSTD_freeCCtx(c); }
};

Status validateHeader(const MrmFile& file) {
    const Header& h = file.header;
    if (h.wavelet != Wavelet::Lazy && h.wavelet != Wavelet::Lifted)
        return invalid("wavelet is neither 0 nor 1");
    if (h.levels < 0 || h.levels > kMaxLevels) return invalid("levels is outside 0..15");
    if (h.levelStep.size() != std::size_t(h.levels))
        return invalid("levelStep does not have one entry per level");
    if (file.base.positions.size() < 3 || file.base.positions.size() > kMaxBaseVertices)
        return invalid("base vertex count is outside 3..2^24");
    if (file.base.faces.empty() || file.base.faces.size() > kMaxBaseFaces)
        return invalid("base face count is outside 1..2^24");
    if (!finiteAll(h.boxMin) || !finiteAll(h.boxMax) || !finiteAll(h.origin) || !std::isfinite(h.epsilon1) ||
        !std::isfinite(h.epsilon2) || !std::isfinite(h.baseStep))
        return invalid("a header double is not finite");
    for (int c = 0; c < 3; ++c)
        if (!(h.boxMin[c] <= h.boxMax[c])) return invalid("boxMin exceeds boxMax");
    if (!(h.epsilon1 >= 0) || !(h.epsilon2 >= 0)) return invalid("epsilon1 or epsilon2 is negative");
    if (!(h.baseStep > 0)) return invalid("baseStep is not positive");
    for (double s : h.levelStep)
        if (!std::isfinite(s) || !(s > 0)) return invalid("a levelStep is not finite and positive");
    if (file.name.size() > kMaxNameBytes) return invalid("name is longer than 1024 bytes");
    if (!isValidUtf8(reinterpret_cast<const std::uint8_t*>(file.name.data()), file.name.size()))
        return invalid("name is not UTF-8");
    return Status::success();
}

Status validateSegments(const MrmFile& file, const std::vector<std::uint64_t>& edgesPerLevel) {
    const int levels = file.header.levels;
    const auto& segs = file.segments;
    if (segs.size() < std::size_t(levels) || segs.size() > kMaxSegments)
        return invalid("segment count " + std::to_string(segs.size()) + " is outside J..2^16");
    if (file.checkpoints.size() != segs.size() + 1)
        return invalid("there must be one checkpoint per segment plus checkpoint 0");
    bool levelSeen[kMaxLevels] = {};
    std::size_t runStart = 0;
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const Segment& s = segs[i];
        const std::string which = "segment " + std::to_string(i + 1);
        if (s.level >= levels) return invalid(which + ": level is not below J");
        if (i > 0 && s.level < segs[i - 1].level) return invalid(which + ": level decreases");
        if (s.edges.size() != s.values.size()) return invalid(which + ": edges and values differ in size");
        if (s.edges.size() > edgesPerLevel[s.level] ||
            s.edges.size() > std::numeric_limits<std::uint32_t>::max())
            return invalid(which + ": more coefficients than edges");
        for (std::size_t e = 0; e < s.edges.size(); ++e) {
            if (e > 0 && s.edges[e] <= s.edges[e - 1])
                return invalid(which + ": edges not strictly increasing");
            if (s.edges[e] >= edgesPerLevel[s.level])
                return invalid(which + ": edge " + std::to_string(s.edges[e]) + " is not below E_j");
        }
        levelSeen[s.level] = true;
        if (i > 0 && s.level != segs[i - 1].level) runStart = i;
        if (i + 1 == segs.size() || segs[i + 1].level != s.level)
            if (auto e = findRepeatedEdge(segs, runStart, i + 1, edgesPerLevel[s.level]))
                return invalid("edge " + std::to_string(*e) + " of level " + std::to_string(s.level) +
                               " is in two segments");
    }
    for (int j = 0; j < levels; ++j)
        if (!levelSeen[j]) return invalid("no segment of level " + std::to_string(j));
    const auto& cps = file.checkpoints;
    if (cps[0].level != kNoLevel) return invalid("checkpoint 0 must have level 255");
    if (cps[0].faces != file.base.faces.size() || cps[0].vertices != file.base.positions.size())
        return invalid("checkpoint 0 must have the faces and vertices of K0");
    for (std::size_t k = 0; k < cps.size(); ++k) {
        if (k > 0 && cps[k].level != segs[k - 1].level)
            return invalid("checkpoint " + std::to_string(k) + ": level differs from its segment's");
        if (!std::isfinite(cps[k].errorBound) || !(cps[k].errorBound >= 0))
            return invalid("checkpoint " + std::to_string(k) + ": errorBound is not finite and non-negative");
    }
    return Status::success();
}

// Appends one frame that records its content size (§2); the CRC of the chunk covers it, so
// zstd's own checksum would be redundant.
Status compressFrame(ZSTD_CCtx* cctx, const std::vector<std::uint8_t>& content,
                     std::vector<std::uint8_t>& out) {
    const std::size_t start = out.size();
    out.resize(start + ZSTD_compressBound(content.size()));
    const std::size_t n =
        ZSTD_compress2(cctx, out.data() + start, out.size() - start, content.data(), content.size());
    if (ZSTD_isError(n)) return invalid(std::string("zstd: ") + ZSTD_getErrorName(n));
    out.resize(start + n);
    return Status::success();
}

void appendChunk(std::vector<std::uint8_t>& out, const ChunkType& type,
                 const std::vector<std::uint8_t>& payload) {
    ByteWriter w(out);
    w.bytes(type.data(), type.size());
    w.u32(std::uint32_t(payload.size()));
    w.bytes(payload.data(), payload.size());
    w.u32(crc32(payload.data(), payload.size(), crc32(type.data(), type.size())));
}

Status write(MrmFile& file, std::vector<std::uint8_t>& out, const WriteOptions& options) {
    if (options.zstdLevel < ZSTD_minCLevel() || options.zstdLevel > ZSTD_maxCLevel())
        return invalid("zstdLevel " + std::to_string(options.zstdLevel) + " is outside zstd's range");
    if (Status s = validateHeader(file); !s.ok()) return s;
    EdgeTable edges;
    if (Status s = buildBaseEdges(file.base.faces, std::uint32_t(file.base.positions.size()), edges); !s.ok())
        return invalid("base complex: " + s.message);
    const std::vector<std::uint64_t> edgesPerLevel =
        edgeCountsPerLevel(edges.endpoints.size(), file.base.faces.size(), file.header.levels);
    edges = {};
    if (Status s = validateSegments(file, edgesPerLevel); !s.ok()) return s;

    std::unique_ptr<ZSTD_CCtx, CCtxDeleter> cctx(ZSTD_createCCtx());
    if (!cctx) return Status::failure(StatusCode::LimitExceeded, "cannot allocate a zstd context");
    ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_compressionLevel, options.zstdLevel);
    ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_contentSizeFlag, 1);
    ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_checksumFlag, 0);

    // BASE: faces, then delta-coded positions whose every step must be an int32 (§5).
    std::vector<std::uint8_t> content, basePayload;
    {
        ByteWriter w(content);
        for (const auto& f : file.base.faces)
            for (std::uint32_t c : f) w.varint(c);
        std::array<std::int64_t, 3> prev{};
        for (const auto& q : file.base.positions)
            for (int c = 0; c < 3; ++c) {
                const std::int64_t delta = std::int64_t(q[c]) - prev[c];
                if (delta < std::numeric_limits<std::int32_t>::min() ||
                    delta > std::numeric_limits<std::int32_t>::max())
                    return invalid("consecutive base positions differ by more than an int32 delta");
                w.svarint(std::int32_t(delta));
                prev[c] = q[c];
            }
    }
    if (Status s = compressFrame(cctx.get(), content, basePayload); !s.ok()) return s;

    std::vector<std::vector<std::uint8_t>> segPayloads(file.segments.size());
    for (std::size_t i = 0; i < file.segments.size(); ++i) {
        const Segment& seg = file.segments[i];
        std::vector<std::uint8_t>& payload = segPayloads[i];
        ByteWriter pw(payload);
        pw.u8(seg.level);
        pw.u32(std::uint32_t(seg.edges.size()));
        if (seg.edges.empty()) continue;
        content.clear();
        ByteWriter w(content);
        for (std::size_t e = 0; e < seg.edges.size(); ++e)
            w.varint(e == 0 ? seg.edges[0] : seg.edges[e] - seg.edges[e - 1] - 1);
        for (int axis = 0; axis < 3; ++axis)
            for (const auto& v : seg.values) w.svarint(v[axis]);
        if (Status s = compressFrame(cctx.get(), content, payload); !s.ok()) return s;
    }
    if (basePayload.size() > kMaxChunkPayload)
        return Status::failure(StatusCode::LimitExceeded, "BASE exceeds 2^31 bytes");
    for (const auto& p : segPayloads)
        if (p.size() > kMaxChunkPayload)
            return Status::failure(StatusCode::LimitExceeded, "a SEGM exceeds 2^31 bytes");

    Header header = file.header;
    header.baseVertexCount = std::uint32_t(file.base.positions.size());
    header.baseFaceCount = std::uint32_t(file.base.faces.size());
    header.segmentCount = std::uint32_t(file.segments.size());
    Vector<Checkpoint> checkpoints = file.checkpoints;
    const std::size_t headSize = kHeadFixedSize + 8 * std::size_t(header.levels);
    std::uint64_t offset = kPreambleSize + kChunkOverhead + headSize +
                           (file.name.empty() ? 0 : kChunkOverhead + file.name.size()) + kChunkOverhead +
                           basePayload.size() + kChunkOverhead + kCheckpointSize * checkpoints.size();
    std::uint64_t coefficients = 0;
    checkpoints[0].endOffset = offset;
    checkpoints[0].coefficients = 0;
    for (std::size_t k = 1; k < checkpoints.size(); ++k) {
        offset += kChunkOverhead + segPayloads[k - 1].size();
        coefficients += file.segments[k - 1].edges.size();
        checkpoints[k].endOffset = offset;
        checkpoints[k].coefficients = coefficients;
    }
    header.coefficientCount = coefficients;

    std::vector<std::uint8_t> bytes, payload;
    bytes.reserve(std::size_t(offset + kChunkOverhead));
    ByteWriter(bytes).bytes(kSignature.data(), kSignature.size());
    ByteWriter(bytes).u32(kFormatVersion);
    {
        ByteWriter w(payload);
        w.u8(std::uint8_t(header.wavelet));
        w.u8(std::uint8_t(header.levels));
        w.u16(0);
        w.u32(header.baseVertexCount), w.u32(header.baseFaceCount), w.u32(header.componentCount);
        w.u32(header.segmentCount);
        w.u64(header.coefficientCount);
        for (double v : header.boxMin) w.f64(v);
        for (double v : header.boxMax) w.f64(v);
        w.f64(header.epsilon1), w.f64(header.epsilon2);
        for (double v : header.origin) w.f64(v);
        w.f64(header.baseStep);
        for (double v : header.levelStep) w.f64(v);
    }
    appendChunk(bytes, kHead, payload);
    if (!file.name.empty())
        appendChunk(bytes, kName, std::vector<std::uint8_t>(file.name.begin(), file.name.end()));
    appendChunk(bytes, kBase, basePayload);
    payload.clear();
    {
        ByteWriter w(payload);
        for (const Checkpoint& c : checkpoints) {
            w.u64(c.endOffset), w.u64(c.coefficients), w.u64(c.faces), w.u64(c.vertices);
            w.u8(c.level);
            w.f64(c.errorBound);
        }
    }
    appendChunk(bytes, kCkpt, payload);
    for (const auto& p : segPayloads) appendChunk(bytes, kSegm, p);
    appendChunk(bytes, kMend, {});
    if (bytes.size() != offset + kChunkOverhead) return invalid("internal: chunk offsets do not add up");

    out.swap(bytes);
    file.header = std::move(header);
    file.checkpoints = std::move(checkpoints);
    return Status::success();
}

} // namespace

Status writeMrm(MrmFile& file, std::vector<std::uint8_t>& out, const WriteOptions& options) {
    out.clear();
    Status s = catchingExceptions("writing", [&] { return write(file, out, options); });
    if (!s.ok()) out.clear();
    return s;
}

} // namespace mrmesh::format
