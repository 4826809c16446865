// The .mrm writer: validate everything first (spec §4-§8 and the §13 rules), then code BASE
// and every SEGM (§15, §16), whose sizes fix every checkpoint's endOffset, then frame the
// chunks. CKPT stores segment sizes, not offsets, so it is coded before the offsets are known.
#include "format/MrmWriter.h"

#include "format/BaseComplexCoding.h"
#include "format/BaseEdges.h"
#include "format/ByteIO.h"
#include "format/ChunkLayout.h"
#include "format/CoefficientCoding.h"
#include "format/Crc32.h"
#include "format/MrmReader.h"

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
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(roundDownToFloat(h.boxMin[c])) || !std::isfinite(roundUpToFloat(h.boxMax[c])))
            return invalid("the box is beyond binary32's range");
    if (!std::isfinite(roundUpToFloat(h.epsilon1)) || !std::isfinite(roundUpToFloat(h.epsilon2)))
        return invalid("epsilon1 or epsilon2 is beyond binary32's range");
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
        if (!std::isfinite(cps[k].errorBound) || !(cps[k].errorBound >= 0) ||
            !std::isfinite(roundUpToFloat(cps[k].errorBound)))
            return invalid("checkpoint " + std::to_string(k) +
                           ": errorBound is not finite, non-negative and within binary32's range");
        if (k > 0 && (cps[k].faces < cps[k - 1].faces || cps[k].vertices < cps[k - 1].vertices))
            return invalid("checkpoint " + std::to_string(k) + ": faces or vertices decrease");
    }
    return Status::success();
}

void appendChunk(std::vector<std::uint8_t>& out, const ChunkType& type,
                 const std::vector<std::uint8_t>& payload) {
    ByteWriter w(out);
    w.bytes(type.data(), type.size());
    w.varint(std::uint32_t(payload.size()));
    w.bytes(payload.data(), payload.size());
    w.u32(crc32(payload.data(), payload.size(), crc32(type.data(), type.size())));
}

// True when decoding `code` would number K⁰ exactly as `base` does (§15 numbers vertices and
// faces in the order its traversal meets them, and §9 builds every level on that numbering).
bool isCodedOrder(const BaseComplexOrder& order) {
    for (std::size_t i = 0; i < order.inputVertex.size(); ++i)
        if (order.inputVertex[i] != i) return false;
    for (std::size_t t = 0; t < order.inputFace.size(); ++t)
        if (order.inputFace[t] != t || order.rotation[t] != 0) return false;
    return true;
}

Status write(MrmFile& file, std::vector<std::uint8_t>& out) {
    if (Status s = validateHeader(file); !s.ok()) return s;
    EdgeTable edges;
    if (Status s = buildBaseEdges(file.base.faces, std::uint32_t(file.base.positions.size()), edges); !s.ok())
        return invalid("base complex: " + s.message);
    const std::vector<std::uint64_t> edgesPerLevel =
        edgeCountsPerLevel(edges.endpoints.size(), file.base.faces.size(), file.header.levels);
    edges = {};
    if (Status s = validateSegments(file, edgesPerLevel); !s.ok()) return s;

    std::vector<std::uint8_t> basePayload;
    BaseComplexOrder order;
    if (Status s = encodeBaseComplex(file.base, basePayload, order); !s.ok())
        return invalid("base complex: " + s.message);
    if (!isCodedOrder(order))
        return invalid("the base complex is not numbered in its coded order (spec §15); renumber it with the "
                       "BaseComplexOrder that encodeBaseComplex returns before building levels on it");

    std::vector<std::vector<std::uint8_t>> segPayloads(file.segments.size());
    for (std::size_t i = 0; i < file.segments.size(); ++i) encodeSegment(file.segments[i], segPayloads[i]);
    if (basePayload.size() > kMaxChunkPayload)
        return Status::failure(StatusCode::LimitExceeded, "BASE exceeds 2^31 bytes");
    for (const auto& p : segPayloads)
        if (p.size() > kMaxChunkPayload)
            return Status::failure(StatusCode::LimitExceeded, "a SEGM exceeds 2^31 bytes");

    // What is stored is what the file says afterwards: binary32 fields rounded the safe way.
    Header header = file.header;
    header.baseVertexCount = std::uint32_t(file.base.positions.size());
    header.baseFaceCount = std::uint32_t(file.base.faces.size());
    header.segmentCount = std::uint32_t(file.segments.size());
    std::array<float, 8> stored;
    for (int c = 0; c < 3; ++c) {
        stored[c] = roundDownToFloat(header.boxMin[c]);
        stored[3 + c] = roundUpToFloat(header.boxMax[c]);
        header.boxMin[c] = stored[c];
        header.boxMax[c] = stored[3 + c];
    }
    stored[6] = roundUpToFloat(header.epsilon1);
    stored[7] = roundUpToFloat(header.epsilon2);
    header.epsilon1 = stored[6];
    header.epsilon2 = stored[7];
    header.componentCount = countBaseComponents(file.base);

    Vector<Checkpoint> checkpoints = file.checkpoints;
    std::vector<std::uint8_t> ckptPayload;
    {
        ByteWriter w(ckptPayload);
        for (std::size_t k = 0; k < checkpoints.size(); ++k) {
            Checkpoint& c = checkpoints[k];
            const float bound = roundUpToFloat(c.errorBound);
            c.errorBound = bound;
            if (k > 0) {
                const Checkpoint& prev = checkpoints[k - 1];
                w.varint(std::uint32_t(c.level - (k == 1 ? 0 : prev.level)));
                w.varint(std::uint32_t(file.segments[k - 1].edges.size()));
                w.varint(std::uint32_t(chunkSize(segPayloads[k - 1].size())));
                w.varint64(c.faces - prev.faces);
                w.varint64(c.vertices - prev.vertices);
            }
            w.f32(bound);
        }
    }
    if (ckptPayload.size() > kMaxChunkPayload)
        return Status::failure(StatusCode::LimitExceeded, "CKPT exceeds 2^31 bytes");

    std::vector<std::uint8_t> headPayload;
    {
        ByteWriter w(headPayload);
        w.u8(std::uint8_t(header.wavelet));
        w.u8(std::uint8_t(header.levels));
        w.varint(header.baseVertexCount), w.varint(header.baseFaceCount), w.varint(header.segmentCount);
        for (float v : stored) w.f32(v);
        for (double v : header.origin) w.f64(v);
        w.f64(header.baseStep);
        for (double v : header.levelStep) {
            // Bit-equal to baseStep costs one byte; -0 and NaN cannot occur (validated > 0).
            w.u8(v == header.baseStep ? 0 : 1);
            if (v != header.baseStep) w.f64(v);
        }
    }

    std::uint64_t offset = kPreambleSize + chunkSize(headPayload.size()) +
                           (file.name.empty() ? 0 : chunkSize(file.name.size())) +
                           chunkSize(basePayload.size()) + chunkSize(ckptPayload.size());
    std::uint64_t coefficients = 0;
    checkpoints[0].endOffset = offset;
    checkpoints[0].coefficients = 0;
    for (std::size_t k = 1; k < checkpoints.size(); ++k) {
        offset += chunkSize(segPayloads[k - 1].size());
        coefficients += file.segments[k - 1].edges.size();
        checkpoints[k].endOffset = offset;
        checkpoints[k].coefficients = coefficients;
    }
    header.coefficientCount = coefficients;

    std::vector<std::uint8_t> bytes;
    bytes.reserve(std::size_t(offset + kMinChunkSize));
    ByteWriter(bytes).bytes(kSignature.data(), kSignature.size());
    ByteWriter(bytes).u32(kFormatVersion);
    appendChunk(bytes, kHead, headPayload);
    if (!file.name.empty())
        appendChunk(bytes, kName, std::vector<std::uint8_t>(file.name.begin(), file.name.end()));
    appendChunk(bytes, kBase, basePayload);
    appendChunk(bytes, kCkpt, ckptPayload);
    for (const auto& p : segPayloads) appendChunk(bytes, kSegm, p);
    appendChunk(bytes, kMend, {});
    if (bytes.size() != offset + kMinChunkSize) return invalid("internal: chunk offsets do not add up");

    out.swap(bytes);
    file.header = std::move(header);
    file.checkpoints = std::move(checkpoints);
    return Status::success();
}

} // namespace

Status writeMrm(MrmFile& file, std::vector<std::uint8_t>& out) {
    out.clear();
    Status s = catchingExceptions("writing", [&] { return write(file, out); });
    if (!s.ok()) out.clear();
    return s;
}

} // namespace mrmesh::format
