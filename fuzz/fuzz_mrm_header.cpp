// The .mrm reader (format/MrmReader.cpp: preamble, varint chunk framing and CRCs, HEAD, the
// range-coded BASE, the compact CKPT table, the range-coded SEGM payloads, MEND, `name`) on
// arbitrary bytes, format version 2. Every input must give a status; an Ok one must satisfy
// fuzz/MrmChecks.h, and the prefix semantics of spec §3/§6 must hold:
//   - the prefix ending where a reached checkpoint ends reads Ok, reaches exactly that
//     checkpoint and holds the same segments;
//   - a prefix cut inside the chunk after it (the checkpoint table pins its extent, §6) reads
//     Ok and reaches that same checkpoint;
//   - a prefix cut before the end of CKPT is Truncated, never another error.
// A complete Ok file must also survive the writer (format/MrmWriter.cpp): what the reader
// accepts the writer writes, the result reads back to the same content, and writing that
// again gives the same bytes (version 2 has no compressor whose output could vary).
// Each input is read twice: as it is, and with its CRCs recomputed (fuzz/RepairCrc.h) so that
// mutations also reach the chunk parsers and the range decoders.
#include "format/MrmReader.h"
#include "format/MrmWriter.h"
#include "fuzz/MrmChecks.h"
#include "fuzz/RepairCrc.h"

#include <algorithm>
#include <cstring>
#include <vector>

using namespace mrmesh::format;

namespace {

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// The content of two readings of a complete file, everything but where the chunks lie.
void checkSameContent(const MrmFile& a, const MrmFile& b) {
    const Header &x = a.header, &y = b.header;
    MRMESH_FUZZ_CHECK(x.wavelet == y.wavelet && x.levels == y.levels &&
                          x.baseVertexCount == y.baseVertexCount && x.baseFaceCount == y.baseFaceCount &&
                          x.componentCount == y.componentCount && x.segmentCount == y.segmentCount &&
                          x.coefficientCount == y.coefficientCount,
                      "rewritten: the same HEAD counts");
    bool same = sameBits(x.epsilon1, y.epsilon1) && sameBits(x.epsilon2, y.epsilon2) &&
                sameBits(x.baseStep, y.baseStep) && x.levelStep.size() == y.levelStep.size();
    for (int c = 0; c < 3; ++c)
        same = same && sameBits(x.boxMin[c], y.boxMin[c]) && sameBits(x.boxMax[c], y.boxMax[c]) &&
               sameBits(x.origin[c], y.origin[c]);
    for (std::size_t j = 0; same && j < x.levelStep.size(); ++j)
        same = sameBits(x.levelStep[j], y.levelStep[j]);
    MRMESH_FUZZ_CHECK(same, "rewritten: the same HEAD fields, bit for bit");
    MRMESH_FUZZ_CHECK(a.base.faces == b.base.faces && a.base.positions == b.base.positions,
                      "rewritten: the same K0 in the same numbering");
    MRMESH_FUZZ_CHECK(a.checkpoints.size() == b.checkpoints.size(), "rewritten: as many checkpoints");
    for (std::size_t k = 0; k < a.checkpoints.size(); ++k) {
        const Checkpoint &p = a.checkpoints[k], &q = b.checkpoints[k];
        MRMESH_FUZZ_CHECK(p.level == q.level && p.coefficients == q.coefficients && p.faces == q.faces &&
                              p.vertices == q.vertices && sameBits(p.errorBound, q.errorBound),
                          "rewritten: the same checkpoint");
    }
    MRMESH_FUZZ_CHECK(a.segments.size() == b.segments.size(), "rewritten: as many segments");
    for (std::size_t i = 0; i < a.segments.size(); ++i)
        MRMESH_FUZZ_CHECK(a.segments[i].level == b.segments[i].level &&
                              a.segments[i].edges == b.segments[i].edges &&
                              a.segments[i].values == b.segments[i].values,
                          "rewritten: the same segment");
    MRMESH_FUZZ_CHECK(a.name == b.name && b.complete, "rewritten: the same name, complete");
}

void checkRewrite(const MrmFile& file, const ReadOptions& options) {
    MrmFile copy = file;
    std::vector<std::uint8_t> bytes;
    const Status written = writeMrm(copy, bytes);
    MRMESH_FUZZ_CHECK(written.ok(), "the writer writes what the reader accepted");
    MrmFile again;
    const Status s = readMrm(bytes.data(), bytes.size(), again, options);
    MRMESH_FUZZ_CHECK(s.ok(), "a rewritten file reads");
    checkSameContent(file, again);
    std::vector<std::uint8_t> twice;
    MRMESH_FUZZ_CHECK(writeMrm(again, twice).ok() && twice == bytes, "writing it again gives the same bytes");
}

void readAndCheck(const std::uint8_t* data, std::size_t size) {
    ReadOptions options;
    options.maxFaces = 1u << 20; // small, so that hostile level counts meet the limit quickly
    MrmFile file;
    const Status status = readMrm(data, size, file, options);
    mrmesh::fuzz::checkNoSwallowedException(status);
    if (!status.ok()) {
        MRMESH_FUZZ_CHECK(file.segments.empty() && file.checkpoints.empty() && file.chunks.empty(),
                          "a failed read leaves an empty MrmFile");
        return;
    }
    mrmesh::fuzz::checkReadFile(file, data, size);

    // A cut before the end of the checkpoint table: the data ends too early, whatever else.
    const std::uint64_t tableEnd = file.checkpoints[0].endOffset;
    {
        MrmFile prefix;
        const Status s = readMrm(data, std::size_t((size ^ 0x5bd1u) % tableEnd), prefix, options);
        MRMESH_FUZZ_CHECK(s.code == StatusCode::Truncated, "a prefix without the whole CKPT is Truncated");
    }

    // A few checkpoints spread over the reached ones keep each input's cost near a few reads.
    const std::uint32_t reached = file.reachedCheckpoint;
    const std::uint32_t stride = std::max<std::uint32_t>(1, reached / 4);
    for (std::uint32_t k = 0; k <= reached; k += stride) {
        const std::uint64_t end = file.checkpoints[k].endOffset;
        const std::uint64_t next = k < reached ? file.checkpoints[k + 1].endOffset : size;
        const std::uint64_t cuts[2] = {end, end + (next - end) / 2};
        for (int c = 0; c < 2; ++c) {
            const std::uint64_t cut = cuts[c];
            if (cut == size || (c == 1 && cut == end)) continue; // the input itself, or no room
            MrmFile prefix;
            const Status s = readMrm(data, std::size_t(cut), prefix, options);
            MRMESH_FUZZ_CHECK(s.ok(), "a prefix from a reached checkpoint to the next reads");
            MRMESH_FUZZ_CHECK(prefix.reachedCheckpoint == k, "that prefix reaches exactly that checkpoint");
            MRMESH_FUZZ_CHECK(!prefix.complete, "a prefix is not complete");
            for (std::uint32_t i = 0; i < k; ++i)
                MRMESH_FUZZ_CHECK(prefix.segments[i].edges == file.segments[i].edges &&
                                      prefix.segments[i].values == file.segments[i].values,
                                  "a prefix holds the same segments");
        }
    }

    if (file.complete) checkRewrite(file, options);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    readAndCheck(data, size);
    std::vector<std::uint8_t> repaired(data, data + size);
    mrmesh::fuzz::repairChunkCrcs(repaired);
    if (!std::equal(repaired.begin(), repaired.end(), data)) readAndCheck(repaired.data(), repaired.size());
    return 0;
}
