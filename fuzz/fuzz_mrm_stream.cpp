// Streaming decode through the C API (codec/decode/mrmesh_decoder.h) with a chunking the
// fuzzer chooses, format version 2 (a piece boundary may fall inside a chunk's varint length,
// which the reader must wait out rather than reject). The input is 2 control bytes followed by
// the .mrm stream: the bytes seed the piece sizes (1..256) and pick, for each reached
// checkpoint, whether to decode it as it arrives. Invariants: feeding in pieces gives exactly
// what readMrm gives for the same bytes (the same status class and reached checkpoint after
// every piece; the chunking never matters), every decode of a reached checkpoint succeeds or
// fails cleanly with buffers of the reported sizes, a geomorph at t = 1 equals the fine
// positions, and a small memory limit is honoured (the counting allocator never holds more
// than it).
#include "mrmesh_decoder.h"

#include "format/MrmReader.h"
#include "fuzz/FuzzCheck.h"
#include "fuzz/RepairCrc.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace {

constexpr std::uint64_t kMemoryLimit = 64u << 20;
constexpr std::uint64_t kMaxFaces = 1u << 17;

struct Counter {
    std::size_t live = 0, peak = 0;
};

void* allocate(void* user, std::size_t size) {
    auto* c = static_cast<Counter*>(user);
    void* p = std::malloc(size ? size : 1);
    if (p) c->peak = std::max(c->peak, c->live += size);
    return p;
}

void deallocate(void* user, void* pointer, std::size_t size) {
    static_cast<Counter*>(user)->live -= size;
    std::free(pointer);
}

void decodeAndCheck(mrm_decoder* d, std::uint32_t k) {
    mrm_lod_request request{};
    request.mode = MRM_LOD_CHECKPOINT;
    request.checkpoint = k;
    mrm_mesh_info mesh{};
    const mrm_result r = mrm_decoder_decode(d, &request, &mesh);
    MRMESH_FUZZ_CHECK(r == MRM_OK || r == MRM_ERROR_INVALID || r == MRM_ERROR_LIMIT ||
                          r == MRM_ERROR_OUT_OF_MEMORY,
                      "a reached checkpoint decodes or fails cleanly");
    if (r != MRM_OK) return;
    MRMESH_FUZZ_CHECK(mesh.checkpoint == k, "the requested checkpoint is decoded");
    std::vector<float> positions(3 * mesh.vertex_count);
    std::vector<std::uint32_t> indices(3 * mesh.triangle_count);
    MRMESH_FUZZ_CHECK(mrm_decoder_write_positions(d, positions.data(), positions.size()) == MRM_OK,
                      "positions");
    MRMESH_FUZZ_CHECK(mrm_decoder_write_indices(d, indices.data(), indices.size()) == MRM_OK, "indices");
    for (std::uint32_t v : indices) MRMESH_FUZZ_CHECK(v < mesh.vertex_count, "an index addresses a vertex");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2) return 0;
    std::uint32_t rng = std::uint32_t(data[0]) << 8 | data[1] | 1u;
    std::vector<std::uint8_t> stream(data + 2, data + size);
    mrmesh::fuzz::repairChunkCrcs(stream);

    Counter counter;
    mrm_allocator allocator{allocate, deallocate, &counter};
    mrm_decoder_options options{};
    options.memory_limit = kMemoryLimit;
    options.max_faces = kMaxFaces;
    options.allocator = &allocator;
    mrm_decoder* d = nullptr;
    MRMESH_FUZZ_CHECK(mrm_decoder_create(&options, &d) == MRM_OK, "create");

    std::uint32_t decodedUpTo = 0;
    bool decodedAny = false;
    for (std::size_t at = 0; at < stream.size();) {
        rng ^= rng << 13, rng ^= rng >> 17, rng ^= rng << 5;
        const std::size_t piece = std::min<std::size_t>(1 + rng % 256, stream.size() - at);
        const mrm_result r = mrm_decoder_feed(d, stream.data() + at, piece);
        at += piece;
        // The same bytes at once: the chunking must not matter.
        mrmesh::format::ReadOptions read;
        read.maxFaces = 1ull << 28;
        mrmesh::format::MrmFile whole;
        const mrmesh::format::Status s = mrmesh::format::readMrm(stream.data(), at, whole, read);
        if (r == MRM_OK) {
            MRMESH_FUZZ_CHECK(s.ok(), "a stream that has its table reads at once too");
            mrm_file_info info{};
            MRMESH_FUZZ_CHECK(mrm_decoder_file_info(d, &info) == MRM_OK, "file info");
            MRMESH_FUZZ_CHECK(info.reached_checkpoint == whole.reachedCheckpoint, "same reached checkpoint");
            MRMESH_FUZZ_CHECK(info.complete == (whole.complete ? 1u : 0u), "same completeness");
            for (; decodedUpTo <= info.reached_checkpoint; ++decodedUpTo)
                if (rng & (1u << (decodedUpTo % 32))) {
                    decodeAndCheck(d, decodedUpTo);
                    decodedAny = true;
                }
        } else if (r == MRM_NEED_MORE_DATA) {
            MRMESH_FUZZ_CHECK(s.code == mrmesh::format::StatusCode::Truncated,
                              "no table yet means truncated");
        } else {
            MRMESH_FUZZ_CHECK(!s.ok() || r == MRM_ERROR_OUT_OF_MEMORY, "a stream error is a read error");
            break;
        }
        MRMESH_FUZZ_CHECK(counter.live <= kMemoryLimit, "the memory limit holds");
    }
    if (decodedAny) {
        mrm_file_info info{};
        if (mrm_decoder_file_info(d, &info) == MRM_OK && info.reached_checkpoint > 0) {
            mrm_mesh_info mesh{};
            if (mrm_decoder_decode_morph(d, 0, info.reached_checkpoint, &mesh) == MRM_OK) {
                std::vector<float> fine(3 * mesh.vertex_count), blend(3 * mesh.vertex_count);
                MRMESH_FUZZ_CHECK(mrm_decoder_write_positions(d, fine.data(), fine.size()) == MRM_OK, "fine");
                MRMESH_FUZZ_CHECK(mrm_decoder_write_morph_positions(d, 1.0f, blend.data(), blend.size()) ==
                                      MRM_OK,
                                  "morph");
                for (std::size_t i = 0; i < fine.size(); ++i)
                    MRMESH_FUZZ_CHECK(fine[i] == blend[i] || std::isnan(fine[i]),
                                      "t = 1 is the fine surface");
            }
        }
    }
    mrm_decoder_destroy(d);
    MRMESH_FUZZ_CHECK(counter.live == 0, "everything allocated is freed");
    return 0;
}
