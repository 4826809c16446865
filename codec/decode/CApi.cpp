// The C API of mrmesh_decoder.h over MrmStreamReader and LodDecoder. Every entry point runs
// inside an AllocationScope of its decoder (so the core's arrays use the caller's allocator
// and limit) and a catch-all: no exception crosses the interface.
#include "mrmesh_decoder.h"

#include "codec/decode/Decoder.h"
#include "codec/decode/IncrementalSynthesis.h"
#include "format/Allocation.h"
#include "format/MrmReader.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <new>
#include <string>

using mrmesh::decode::LodDecoder;
using mrmesh::decode::LodMode;
using mrmesh::decode::LodRequest;
using mrmesh::format::AllocationHook;
using mrmesh::format::AllocationScope;
using mrmesh::format::Status;
using mrmesh::format::StatusCode;

namespace {

constexpr std::uint64_t kDefaultMemoryLimit = 1ull << 30;
constexpr std::uint64_t kDefaultMaxFaces = 1ull << 28;

struct DecoderState {
    explicit DecoderState(const mrmesh::format::ReadOptions& o) : reader(o) {}
    mrmesh::format::MrmStreamReader reader;
    LodDecoder lod;
    // Moves between checkpoints apply or remove the coefficients that differ.
    mrmesh::decode::IncrementalSynthesis cache;
    mrmesh::decode::DecodeOptions options;
    std::string message;
    bool decoded = false; // lod holds a mesh
    bool morph = false;   // ... prepared by decode_morph
};

} // namespace

struct mrm_decoder {
    AllocationHook hook; // first: every container below frees through it
    std::unique_ptr<DecoderState> state;
};

namespace {

// A failed allocation under the hook's limit or by the caller's allocator is "out of memory";
// the core reports it as LimitExceeded, so the hook's state tells the two apart.
struct Refusals {
    AllocationHook& hook;
    std::uint64_t before;
    explicit Refusals(AllocationHook& h) : hook(h), before(h.refused) {}
    bool happened() const { return hook.refused != before; }
};

mrm_result resultOf(const Status& s, bool outOfMemory) {
    switch (s.code) {
    case StatusCode::Ok:
        return MRM_OK;
    case StatusCode::Truncated:
        return MRM_NEED_MORE_DATA;
    case StatusCode::BadSignature:
        return MRM_ERROR_BAD_SIGNATURE;
    case StatusCode::UnsupportedVersion:
        return MRM_ERROR_UNSUPPORTED_VERSION;
    case StatusCode::UnsupportedChunk:
        return MRM_ERROR_UNSUPPORTED_CHUNK;
    case StatusCode::ChecksumMismatch:
        return MRM_ERROR_CHECKSUM;
    case StatusCode::Invalid:
        return MRM_ERROR_INVALID;
    case StatusCode::LimitExceeded:
        return outOfMemory ? MRM_ERROR_OUT_OF_MEMORY : MRM_ERROR_LIMIT;
    case StatusCode::BadRequest:
        return MRM_ERROR_BAD_REQUEST;
    }
    return MRM_ERROR_INVALID;
}

// Runs f (returning mrm_result) in the decoder's allocation scope, recording its message.
template <class F> mrm_result guarded(mrm_decoder* d, F&& f) {
    if (!d || !d->state) return MRM_ERROR_BAD_ARGUMENT;
    AllocationScope scope(&d->hook);
    DecoderState& st = *d->state;
    try {
        st.message.clear();
        return f(st);
    } catch (const std::bad_alloc&) {
        try {
            st.message = "out of memory";
        } catch (...) {
        }
        return MRM_ERROR_OUT_OF_MEMORY;
    } catch (...) {
        try {
            st.message = "unexpected internal error";
        } catch (...) {
        }
        return MRM_ERROR_INVALID;
    }
}

mrm_result failWith(DecoderState& st, mrm_result r, const char* message) {
    st.message = message;
    return r;
}

mrm_result fromStatus(DecoderState& st, const Status& s, const Refusals& refusals) {
    if (s.ok()) return MRM_OK;
    st.message = s.message;
    return resultOf(s, refusals.happened());
}

// Queries need the checkpoint table; after a stream error they repeat that error.
mrm_result needTable(DecoderState& st) {
    const Status& s = st.reader.status();
    if (!s.ok()) {
        st.message = s.message;
        return resultOf(s, false);
    }
    if (st.reader.tableReady()) return MRM_OK;
    st.message = "the checkpoint table has not arrived";
    return MRM_NEED_MORE_DATA;
}

template <class F>
mrm_result writeOut(const mrm_decoder* decoder, const void* out, size_t capacity, std::uint64_t needed,
                    F&& write) {
    return guarded(const_cast<mrm_decoder*>(decoder), [&](DecoderState& st) {
        if (!st.decoded) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "nothing decoded yet");
        if (!out && needed) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "out is NULL");
        if (capacity < needed) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "the buffer is too small");
        return write(st);
    });
}

void describeMesh(const DecoderState& st, mrm_mesh_info* out) {
    if (!out) return;
    mrm_mesh_info m{};
    m.vertex_count = st.lod.vertexCount();
    m.triangle_count = st.lod.triangleCount();
    m.checkpoint = st.lod.checkpoint();
    m.level = std::uint32_t(st.lod.level());
    m.error_bound = st.lod.errorBound();
    *out = m;
}

} // namespace

extern "C" {

const char* mrm_result_name(int result) {
    switch (result) {
    case MRM_OK:
        return "MRM_OK";
    case MRM_NEED_MORE_DATA:
        return "MRM_NEED_MORE_DATA";
    case MRM_ERROR_BAD_SIGNATURE:
        return "MRM_ERROR_BAD_SIGNATURE";
    case MRM_ERROR_UNSUPPORTED_VERSION:
        return "MRM_ERROR_UNSUPPORTED_VERSION";
    case MRM_ERROR_UNSUPPORTED_CHUNK:
        return "MRM_ERROR_UNSUPPORTED_CHUNK";
    case MRM_ERROR_CHECKSUM:
        return "MRM_ERROR_CHECKSUM";
    case MRM_ERROR_INVALID:
        return "MRM_ERROR_INVALID";
    case MRM_ERROR_LIMIT:
        return "MRM_ERROR_LIMIT";
    case MRM_ERROR_OUT_OF_MEMORY:
        return "MRM_ERROR_OUT_OF_MEMORY";
    case MRM_ERROR_BAD_REQUEST:
        return "MRM_ERROR_BAD_REQUEST";
    case MRM_ERROR_BAD_ARGUMENT:
        return "MRM_ERROR_BAD_ARGUMENT";
    }
    return "unknown";
}

mrm_result mrm_decoder_create(const mrm_decoder_options* options, mrm_decoder** out) {
    if (!out) return MRM_ERROR_BAD_ARGUMENT;
    *out = nullptr;
    mrm_decoder_options o{};
    if (options) o = *options;
    if (o.allocator && (!o.allocator->allocate || !o.allocator->deallocate)) return MRM_ERROR_BAD_ARGUMENT;
    mrm_decoder* d = new (std::nothrow) mrm_decoder;
    if (!d) return MRM_ERROR_OUT_OF_MEMORY;
    d->hook.limit = o.memory_limit ? o.memory_limit : kDefaultMemoryLimit;
    if (o.allocator) {
        d->hook.allocate = o.allocator->allocate;
        d->hook.deallocate = o.allocator->deallocate;
        d->hook.user = o.allocator->user;
    }
    try {
        AllocationScope scope(&d->hook);
        // max_faces limits what a decode builds, not what the stream may hold: a renderer that
        // caps it still gets every checkpoint within the cap. The reader keeps the format's own
        // bound (its memory is the data's, under the memory limit).
        const std::uint64_t maxFaces = o.max_faces ? o.max_faces : kDefaultMaxFaces;
        mrmesh::format::ReadOptions read;
        read.maxFaces = std::max(maxFaces, kDefaultMaxFaces);
        d->state = std::make_unique<DecoderState>(read);
        d->state->options.maxFaces = maxFaces;
    } catch (...) {
        delete d;
        return MRM_ERROR_OUT_OF_MEMORY;
    }
    *out = d;
    return MRM_OK;
}

void mrm_decoder_destroy(mrm_decoder* decoder) {
    if (!decoder) return;
    {
        AllocationScope scope(&decoder->hook);
        decoder->state.reset();
    }
    delete decoder;
}

const char* mrm_decoder_message(const mrm_decoder* decoder) {
    if (!decoder || !decoder->state) return "no decoder";
    return decoder->state->message.c_str();
}

mrm_result mrm_decoder_feed(mrm_decoder* decoder, const void* data, size_t size) {
    return guarded(decoder, [&](DecoderState& st) {
        if (!data && size) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "data is NULL");
        const Refusals refusals(decoder->hook);
        const Status s = st.reader.feed(static_cast<const std::uint8_t*>(data), size);
        if (!s.ok()) {
            st.decoded = st.morph = false;
            st.lod = LodDecoder{};
            return fromStatus(st, s, refusals);
        }
        return st.reader.tableReady() ? MRM_OK : MRM_NEED_MORE_DATA;
    });
}

mrm_result mrm_decoder_finish(mrm_decoder* decoder) {
    return guarded(decoder, [&](DecoderState& st) {
        const Refusals refusals(decoder->hook);
        return fromStatus(st, st.reader.finish(), refusals);
    });
}

mrm_result mrm_decoder_file_info(const mrm_decoder* decoder, mrm_file_info* out) {
    auto* d = const_cast<mrm_decoder*>(decoder); // guarded() sets the message only
    return guarded(d, [&](DecoderState& st) {
        if (!out) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "out is NULL");
        if (mrm_result r = needTable(st); r != MRM_OK) return r;
        const mrmesh::format::MrmFile& f = st.reader.file();
        mrm_file_info info{};
        info.format_version = mrmesh::format::kFormatVersion;
        info.levels = std::uint32_t(f.header.levels);
        info.wavelet = std::uint32_t(f.header.wavelet);
        info.base_vertices = f.header.baseVertexCount;
        info.base_faces = f.header.baseFaceCount;
        info.checkpoints = std::uint32_t(f.checkpoints.size());
        info.reached_checkpoint = f.reachedCheckpoint;
        info.complete = f.complete ? 1 : 0;
        info.coefficients = f.header.coefficientCount;
        info.bytes_received = st.reader.bytesReceived();
        for (int a = 0; a < 3; ++a) {
            info.box_min[a] = f.header.boxMin[a];
            info.box_max[a] = f.header.boxMax[a];
        }
        info.eps1 = f.header.epsilon1;
        info.eps2 = f.header.epsilon2;
        *out = info;
        return MRM_OK;
    });
}

mrm_result mrm_decoder_checkpoint_info(const mrm_decoder* decoder, uint32_t index, mrm_checkpoint_info* out) {
    auto* d = const_cast<mrm_decoder*>(decoder);
    return guarded(d, [&](DecoderState& st) {
        if (!out) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "out is NULL");
        if (mrm_result r = needTable(st); r != MRM_OK) return r;
        const mrmesh::format::MrmFile& f = st.reader.file();
        if (index >= f.checkpoints.size()) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "no such checkpoint");
        const mrmesh::format::Checkpoint& c = f.checkpoints[index];
        mrm_checkpoint_info info{};
        info.end_offset = c.endOffset;
        info.coefficients = c.coefficients;
        info.faces = c.faces;
        info.vertices = c.vertices;
        info.level = c.level == mrmesh::format::kNoLevel ? -1 : int32_t(c.level);
        info.reached = index <= f.reachedCheckpoint ? 1 : 0;
        info.error_bound = c.errorBound;
        *out = info;
        return MRM_OK;
    });
}

mrm_result mrm_decoder_decode(mrm_decoder* decoder, const mrm_lod_request* request, mrm_mesh_info* out) {
    return guarded(decoder, [&](DecoderState& st) {
        if (!request) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "request is NULL");
        if (mrm_result r = needTable(st); r != MRM_OK) return r;
        const mrmesh::format::MrmFile& f = st.reader.file();
        LodRequest r;
        switch (request->mode) {
        case MRM_LOD_COMPLETE:
            r.mode = LodMode::Complete;
            break;
        case MRM_LOD_CHECKPOINT:
            r.mode = LodMode::Checkpoint;
            r.checkpoint = request->checkpoint;
            break;
        case MRM_LOD_TOLERANCE:
            if (!(request->tolerance >= 0))
                return failWith(st, MRM_ERROR_BAD_ARGUMENT, "tolerance is negative or NaN");
            r.mode = LodMode::Tolerance;
            r.tolerance = request->tolerance;
            break;
        case MRM_LOD_FACES:
            r.mode = LodMode::Faces;
            r.faces = request->faces;
            break;
        case MRM_LOD_BYTES: { // the last checkpoint whose data ends within the budget
            std::uint32_t k = 0;
            bool found = false;
            for (std::uint32_t c = 0; c <= f.reachedCheckpoint; ++c)
                if (f.checkpoints[c].endOffset <= request->bytes) {
                    k = c;
                    found = true;
                }
            if (!found)
                return failWith(st, MRM_ERROR_BAD_REQUEST, "the byte budget ends before checkpoint 0");
            r.mode = LodMode::Checkpoint;
            r.checkpoint = k;
            break;
        }
        case MRM_LOD_LEVEL:
            if (request->level > std::uint32_t(mrmesh::format::kMaxLevels))
                return failWith(st, MRM_ERROR_BAD_REQUEST, "level beyond the file's levels");
            r.mode = LodMode::Level;
            r.level = int(request->level);
            break;
        default:
            return failWith(st, MRM_ERROR_BAD_ARGUMENT, "unknown LOD mode");
        }
        mrmesh::decode::DecodeOptions options = st.options;
        options.adaptive = request->uniform == 0;
        const Refusals refusals(decoder->hook);
        LodDecoder next;
        Status s = next.prepare(f, r, options, st.cache);
        if (!s.ok() && refusals.happened()) {
            // The cache holds a whole K^held besides the output: under a tight memory limit,
            // give it up and decode from scratch.
            st.cache = mrmesh::decode::IncrementalSynthesis{};
            s = next.prepare(f, r, options);
        }
        if (!s.ok()) return fromStatus(st, s, refusals);
        st.lod = std::move(next);
        st.decoded = true;
        st.morph = false;
        describeMesh(st, out);
        return MRM_OK;
    });
}

mrm_result mrm_decoder_decode_morph(mrm_decoder* decoder, uint32_t coarse, uint32_t fine,
                                    mrm_mesh_info* out) {
    return guarded(decoder, [&](DecoderState& st) {
        if (mrm_result r = needTable(st); r != MRM_OK) return r;
        if (coarse > fine) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "coarse checkpoint after fine");
        const Refusals refusals(decoder->hook);
        LodDecoder next;
        const Status s = next.prepareMorph(st.reader.file(), coarse, fine, st.options);
        if (!s.ok()) return fromStatus(st, s, refusals);
        st.lod = std::move(next);
        st.decoded = st.morph = true;
        describeMesh(st, out);
        return MRM_OK;
    });
}

mrm_result mrm_decoder_write_positions(const mrm_decoder* decoder, float* out, size_t capacity) {
    const std::uint64_t n = decoder && decoder->state ? 3 * decoder->state->lod.vertexCount() : 0;
    return writeOut(decoder, out, capacity, n, [&](DecoderState& st) {
        st.lod.writePositions(out);
        return MRM_OK;
    });
}

mrm_result mrm_decoder_write_positions_f64(const mrm_decoder* decoder, double* out, size_t capacity) {
    const std::uint64_t n = decoder && decoder->state ? 3 * decoder->state->lod.vertexCount() : 0;
    return writeOut(decoder, out, capacity, n, [&](DecoderState& st) {
        st.lod.writePositions(out);
        return MRM_OK;
    });
}

mrm_result mrm_decoder_write_normals(const mrm_decoder* decoder, float* out, size_t capacity) {
    const std::uint64_t n = decoder && decoder->state ? 3 * decoder->state->lod.vertexCount() : 0;
    return writeOut(decoder, out, capacity, n, [&](DecoderState& st) {
        st.lod.writeNormals(out);
        return MRM_OK;
    });
}

mrm_result mrm_decoder_write_indices(const mrm_decoder* decoder, uint32_t* out, size_t capacity) {
    const std::uint64_t n = decoder && decoder->state ? 3 * decoder->state->lod.triangleCount() : 0;
    return writeOut(decoder, out, capacity, n, [&](DecoderState& st) {
        st.lod.writeIndices(out);
        return MRM_OK;
    });
}

mrm_result mrm_decoder_write_morph_positions(const mrm_decoder* decoder, float t, float* out,
                                             size_t capacity) {
    const std::uint64_t n = decoder && decoder->state ? 3 * decoder->state->lod.vertexCount() : 0;
    return writeOut(decoder, out, capacity, n, [&](DecoderState& st) {
        if (!st.morph) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "no morph prepared");
        if (!(t >= 0 && t <= 1)) return failWith(st, MRM_ERROR_BAD_ARGUMENT, "t outside [0, 1]");
        st.lod.writeMorphPositions(t, out);
        return MRM_OK;
    });
}

} // extern "C"
