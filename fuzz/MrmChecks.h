// What every Ok reading of an .mrm stream must satisfy whatever the bytes were (the reader's
// contract in format/MrmReader.h, spec/FORMAT.md §3-§8, format version 2), shared by the two
// .mrm targets that call readMrm themselves. Besides the counts it re-checks, independently
// of the reader, what version 2 derives rather than stores: the component and coefficient
// counts (§4), every checkpoint's offset, coefficients and level from the compact CKPT table
// (§6), each segment's level and count taken from it (§7), and the varint framing of every
// chunk the reader reports (§3).
#pragma once

#include "format/BaseEdges.h"
#include "format/ByteIO.h"
#include "format/ChunkLayout.h"
#include "format/Crc32.h"
#include "format/MrmFile.h"
#include "format/Status.h"
#include "fuzz/FuzzCheck.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh::fuzz {

namespace detail {

// A stored f32 widened to binary64 (spec §2): finite and exactly a binary32 value.
inline bool isStoredF32(double v) {
    return std::isfinite(v) && double(float(v)) == v;
}

} // namespace detail

inline void checkReadFile(const format::MrmFile& f, const std::uint8_t* data, std::size_t size) {
    using namespace format;
    const Header& h = f.header;
    MRMESH_FUZZ_CHECK(f.base.faces.size() == h.baseFaceCount, "BASE holds HEAD's face count");
    MRMESH_FUZZ_CHECK(f.base.positions.size() == h.baseVertexCount, "BASE holds HEAD's vertex count");
    for (const auto& face : f.base.faces)
        for (auto c : face) MRMESH_FUZZ_CHECK(c < h.baseVertexCount, "a base corner indexes no vertex");
    MRMESH_FUZZ_CHECK(h.componentCount == countBaseComponents(f.base), "componentCount is derived from BASE");
    MRMESH_FUZZ_CHECK(h.componentCount >= 1 && h.componentCount <= h.baseFaceCount, "1..r components");
    MRMESH_FUZZ_CHECK(h.levelStep.size() == std::size_t(h.levels), "one step per level");
    MRMESH_FUZZ_CHECK(h.baseStep > 0 && std::isfinite(h.baseStep), "baseStep finite and positive");
    for (double s : h.levelStep)
        MRMESH_FUZZ_CHECK(s > 0 && std::isfinite(s), "levelStep finite and positive");
    for (int c = 0; c < 3; ++c) {
        MRMESH_FUZZ_CHECK(detail::isStoredF32(h.boxMin[c]) && detail::isStoredF32(h.boxMax[c]),
                          "the box is binary32");
        MRMESH_FUZZ_CHECK(h.boxMin[c] <= h.boxMax[c], "boxMin <= boxMax");
        MRMESH_FUZZ_CHECK(std::isfinite(h.origin[c]), "origin finite");
    }
    MRMESH_FUZZ_CHECK(detail::isStoredF32(h.epsilon1) && detail::isStoredF32(h.epsilon2) && h.epsilon1 >= 0 &&
                          h.epsilon2 >= 0,
                      "epsilon1 and epsilon2 binary32, non-negative");

    // The checkpoint table (§6): what the reader derived from levelIncrease, count and
    // segmentBytes.
    MRMESH_FUZZ_CHECK(f.checkpoints.size() == std::size_t(h.segmentCount) + 1, "S + 1 checkpoints");
    MRMESH_FUZZ_CHECK(h.segmentCount >= std::uint32_t(h.levels), "S >= J");
    MRMESH_FUZZ_CHECK(h.coefficientCount == f.checkpoints.back().coefficients,
                      "coefficientCount is the sum of the CKPT counts");
    const Checkpoint& c0 = f.checkpoints[0];
    MRMESH_FUZZ_CHECK(c0.coefficients == 0 && c0.level == kNoLevel && c0.faces == h.baseFaceCount &&
                          c0.vertices == h.baseVertexCount,
                      "checkpoint 0 is K0");
    std::vector<bool> levelSeen(std::size_t(h.levels), false);
    for (std::size_t k = 0; k < f.checkpoints.size(); ++k) {
        const Checkpoint& c = f.checkpoints[k];
        MRMESH_FUZZ_CHECK(detail::isStoredF32(c.errorBound) && c.errorBound >= 0,
                          "a bound is binary32 and non-negative");
        if (k == 0) continue;
        const Checkpoint& p = f.checkpoints[k - 1];
        MRMESH_FUZZ_CHECK(c.level < h.levels, "a checkpoint level below J");
        MRMESH_FUZZ_CHECK(k == 1 || c.level >= p.level, "levels do not decrease");
        MRMESH_FUZZ_CHECK(c.endOffset >= p.endOffset + kMinSegmentChunk, "segmentBytes >= 9");
        MRMESH_FUZZ_CHECK(c.coefficients >= p.coefficients && c.faces >= p.faces && c.vertices >= p.vertices,
                          "counts do not decrease");
        levelSeen[c.level] = true;
    }
    for (int j = 0; j < h.levels; ++j)
        MRMESH_FUZZ_CHECK(levelSeen[std::size_t(j)], "every level has a segment");

    // The segments (§7): level and count from CKPT, edges strictly increasing and below E_j.
    MRMESH_FUZZ_CHECK(f.reachedCheckpoint <= h.segmentCount, "reached checkpoint exists");
    MRMESH_FUZZ_CHECK(f.segments.size() == f.reachedCheckpoint, "one segment per reached checkpoint");
    MRMESH_FUZZ_CHECK(!f.complete || f.reachedCheckpoint == h.segmentCount, "complete reaches the last");
    for (std::size_t k = 0; k <= f.reachedCheckpoint; ++k)
        MRMESH_FUZZ_CHECK(f.checkpoints[k].endOffset <= size, "a reached checkpoint ends inside the data");
    std::vector<std::uint64_t> edgesPerLevel;
    if (!f.segments.empty()) {
        EdgeTable edges;
        MRMESH_FUZZ_CHECK(buildBaseEdges(f.base.faces, h.baseVertexCount, edges).ok(), "K0 is valid");
        edgesPerLevel = edgeCountsPerLevel(edges.endpoints.size(), h.baseFaceCount, h.levels);
    }
    for (std::size_t i = 0; i < f.segments.size(); ++i) {
        const Segment& s = f.segments[i];
        const Checkpoint& c = f.checkpoints[i + 1];
        MRMESH_FUZZ_CHECK(s.level == c.level, "segment level is its checkpoint's");
        MRMESH_FUZZ_CHECK(s.edges.size() == s.values.size(), "one value per edge");
        MRMESH_FUZZ_CHECK(s.edges.size() == c.coefficients - f.checkpoints[i].coefficients,
                          "segment count is its checkpoint's");
        for (std::size_t e = 0; e < s.edges.size(); ++e) {
            MRMESH_FUZZ_CHECK(e == 0 || s.edges[e - 1] < s.edges[e], "edges strictly increasing");
            MRMESH_FUZZ_CHECK(s.edges[e] < edgesPerLevel[s.level], "an edge below E_j");
        }
    }

    // The chunks the reader reports: contiguous from the preamble on, each a well-framed
    // chunk of these bytes (type, minimal varint length, payload, a CRC that matches), HEAD
    // first, SEGM k ending at endOffset_k, MEND last and 9 bytes when the file is complete.
    std::uint64_t at = kPreambleSize;
    std::size_t segm = 0;
    bool sawCkpt = false;
    for (std::size_t i = 0; i < f.chunks.size(); ++i) {
        const ChunkExtent& chunk = f.chunks[i];
        MRMESH_FUZZ_CHECK(chunk.offset == at, "chunks follow each other");
        MRMESH_FUZZ_CHECK(chunk.bytes >= kMinChunkSize && chunk.offset + chunk.bytes <= size,
                          "a chunk lies inside the data");
        const std::uint8_t* p = data + chunk.offset;
        MRMESH_FUZZ_CHECK(chunk.type == std::string(reinterpret_cast<const char*>(p), 4), "the chunk's type");
        ByteReader lengthField(p + 4, std::size_t(std::min<std::uint64_t>(chunk.bytes - 4, 5)));
        std::uint32_t length = 0;
        MRMESH_FUZZ_CHECK(lengthField.varint(length), "a valid varint length");
        MRMESH_FUZZ_CHECK(chunkSize(length) == chunk.bytes, "the chunk's size is its framing's");
        const std::uint8_t* payload = p + 4 + lengthField.position();
        MRMESH_FUZZ_CHECK(loadU32(payload + length) == crc32(payload, length, crc32(p, 4)),
                          "the CRC matches");
        if (i == 0) MRMESH_FUZZ_CHECK(chunk.type == "HEAD", "HEAD comes first");
        if (chunk.type == "CKPT") {
            MRMESH_FUZZ_CHECK(chunk.offset + chunk.bytes == c0.endOffset, "endOffset_0 is the end of CKPT");
            sawCkpt = true;
        }
        if (chunk.type == "SEGM") {
            ++segm;
            MRMESH_FUZZ_CHECK(segm <= f.reachedCheckpoint &&
                                  chunk.offset + chunk.bytes == f.checkpoints[segm].endOffset,
                              "SEGM k ends at endOffset_k");
        }
        if (chunk.type == "MEND") {
            MRMESH_FUZZ_CHECK(f.complete && i + 1 == f.chunks.size() && chunk.bytes == kMinChunkSize &&
                                  chunk.offset + chunk.bytes == size,
                              "MEND is empty and ends the complete file");
        }
        at = chunk.offset + chunk.bytes;
    }
    MRMESH_FUZZ_CHECK(sawCkpt, "an Ok read has the checkpoint table");
    MRMESH_FUZZ_CHECK(segm == f.segments.size(), "one SEGM chunk per segment");
    MRMESH_FUZZ_CHECK(!f.complete || f.chunks.back().type == "MEND", "a complete file ends with MEND");
}

// readMrm turns an exception it did not expect into Invalid with this message so that callers
// of the C API never see one; under fuzzing it marks a bug (an unchecked .at(), say).
inline void checkNoSwallowedException(const format::Status& s) {
    MRMESH_FUZZ_CHECK(s.message.find("unexpected exception") == std::string::npos,
                      "the reader swallowed an unexpected exception");
}

} // namespace mrmesh::fuzz
