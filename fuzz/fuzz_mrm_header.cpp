// The .mrm reader (format/MrmReader.cpp: preamble, chunk framing and CRCs, HEAD, BASE, the
// CKPT table, SEGM, MEND, `name`) on arbitrary bytes. Every input must give a status; an Ok
// one must satisfy fuzz/MrmChecks.h, and the prefix semantics of spec §3/§6 must hold: the
// prefix ending where a reached checkpoint ends reads Ok, reaches exactly that checkpoint and
// holds the same segments. Each input is read twice: as it is, and with its CRCs recomputed
// (fuzz/RepairCrc.h) so that mutations also reach the chunk parsers.
#include "format/MrmReader.h"
#include "fuzz/MrmChecks.h"
#include "fuzz/RepairCrc.h"

#include <algorithm>
#include <vector>

using namespace mrmesh::format;

namespace {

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
    mrmesh::fuzz::checkReadFile(file, size);

    // A few checkpoints spread over the reached ones keep each input's cost near one read.
    const std::uint32_t reached = file.reachedCheckpoint;
    const std::uint32_t stride = std::max<std::uint32_t>(1, reached / 4);
    for (std::uint32_t k = 0; k <= reached; k += stride) {
        const std::uint64_t end = file.checkpoints[k].endOffset;
        if (k == reached && end == size) break; // the input itself
        MrmFile prefix;
        const Status s = readMrm(data, std::size_t(end), prefix, options);
        MRMESH_FUZZ_CHECK(s.ok(), "a prefix ending at a reached checkpoint reads");
        MRMESH_FUZZ_CHECK(prefix.reachedCheckpoint == k, "that prefix reaches exactly that checkpoint");
        MRMESH_FUZZ_CHECK(!prefix.complete || k == file.header.segmentCount,
                          "a prefix is complete only at S");
        for (std::uint32_t i = 0; i < k; ++i)
            MRMESH_FUZZ_CHECK(prefix.segments[i].edges == file.segments[i].edges &&
                                  prefix.segments[i].values == file.segments[i].values,
                              "a prefix holds the same segments");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    readAndCheck(data, size);
    std::vector<std::uint8_t> repaired(data, data + size);
    mrmesh::fuzz::repairChunkCrcs(repaired);
    if (!std::equal(repaired.begin(), repaired.end(), data)) readAndCheck(repaired.data(), repaired.size());
    return 0;
}
