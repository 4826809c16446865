// What every Ok reading of an .mrm stream must satisfy whatever the bytes were (the reader's
// contract in format/MrmReader.h, spec §3-§7), shared by the two .mrm targets.
#pragma once

#include "format/MrmFile.h"
#include "format/Status.h"
#include "fuzz/FuzzCheck.h"

#include <cstddef>
#include <string>

namespace mrmesh::fuzz {

inline void checkReadFile(const format::MrmFile& f, std::size_t size) {
    MRMESH_FUZZ_CHECK(f.base.faces.size() == f.header.baseFaceCount, "BASE holds HEAD's face count");
    MRMESH_FUZZ_CHECK(f.base.positions.size() == f.header.baseVertexCount, "BASE holds HEAD's vertex count");
    for (const auto& face : f.base.faces)
        for (auto c : face)
            MRMESH_FUZZ_CHECK(c < f.header.baseVertexCount, "a base corner indexes no vertex");
    MRMESH_FUZZ_CHECK(f.header.levelStep.size() == std::size_t(f.header.levels), "one step per level");
    MRMESH_FUZZ_CHECK(f.checkpoints.size() == std::size_t(f.header.segmentCount) + 1, "S + 1 checkpoints");
    MRMESH_FUZZ_CHECK(f.reachedCheckpoint <= f.header.segmentCount, "reached checkpoint exists");
    MRMESH_FUZZ_CHECK(f.segments.size() == f.reachedCheckpoint, "one segment per reached checkpoint");
    MRMESH_FUZZ_CHECK(!f.complete || f.reachedCheckpoint == f.header.segmentCount,
                      "complete reaches the last");
    for (std::size_t k = 0; k <= f.reachedCheckpoint; ++k)
        MRMESH_FUZZ_CHECK(f.checkpoints[k].endOffset <= size, "a reached checkpoint ends inside the data");
    for (std::size_t i = 0; i < f.segments.size(); ++i) {
        const format::Segment& s = f.segments[i];
        MRMESH_FUZZ_CHECK(s.level < f.header.levels, "segment level below J");
        MRMESH_FUZZ_CHECK(s.level == f.checkpoints[i + 1].level, "segment level matches its checkpoint");
        MRMESH_FUZZ_CHECK(s.edges.size() == s.values.size(), "one value per edge");
        for (std::size_t e = 1; e < s.edges.size(); ++e)
            MRMESH_FUZZ_CHECK(s.edges[e - 1] < s.edges[e], "edges strictly increasing");
    }
    std::uint64_t previousEnd = 0;
    for (const auto& chunk : f.chunks) {
        MRMESH_FUZZ_CHECK(chunk.offset >= previousEnd, "chunks in file order, not overlapping");
        MRMESH_FUZZ_CHECK(chunk.offset + chunk.bytes <= size, "a chunk lies inside the data");
        previousEnd = chunk.offset + chunk.bytes;
    }
}

// readMrm turns an exception it did not expect into Invalid with this message so that callers
// of the C API never see one; under fuzzing it marks a bug (an unchecked .at(), say).
inline void checkNoSwallowedException(const format::Status& s) {
    MRMESH_FUZZ_CHECK(s.message.find("unexpected exception") == std::string::npos,
                      "the reader swallowed an unexpected exception");
}

} // namespace mrmesh::fuzz
