// The C form of the encoder API (<mrmesh/mrmesh_encoder.h>) over mrmesh::encode: options
// translated, the result kept in an opaque object, no exception across the boundary.
#include <mrmesh/encoder.h>
#include <mrmesh/mrmesh_encoder.h>

#include <new>

struct mrm_encoding {
    mrmesh::EncoderResult result;
};

namespace {

mrm_encode_result cResult(mrmesh::EncoderStatus status) {
    switch (status) {
    case mrmesh::EncoderStatus::Ok:
        return MRM_ENCODE_OK;
    case mrmesh::EncoderStatus::InvalidArgument:
        return MRM_ENCODE_INVALID_ARGUMENT;
    case mrmesh::EncoderStatus::InvalidMesh:
        return MRM_ENCODE_INVALID_MESH;
    case mrmesh::EncoderStatus::CannotEncode:
        return MRM_ENCODE_CANNOT_ENCODE;
    case mrmesh::EncoderStatus::Cancelled:
        return MRM_ENCODE_CANCELLED;
    case mrmesh::EncoderStatus::OutOfMemory:
        return MRM_ENCODE_OUT_OF_MEMORY;
    case mrmesh::EncoderStatus::Internal:
        break;
    }
    return MRM_ENCODE_INTERNAL;
}

// InvalidArgument with a message when the C options name no valid choice.
bool translate(const mrm_encode_options& c, mrmesh::EncoderOptions& o, std::string& message) {
    if (c.wavelet > 1 || c.sampling > 2) {
        message = c.wavelet > 1 ? "wavelet must be 0 (lifted) or 1 (lazy)"
                                : "sampling must be 0 (hybrid), 1 (parametric) or 2 (geometric)";
        return false;
    }
    o.eps1 = {c.eps1, c.eps1_percent != 0};
    o.eps2 = {c.eps2, c.eps2_percent != 0};
    o.wavelet = c.wavelet == 1 ? mrmesh::Wavelet::Lazy : mrmesh::Wavelet::Lifted;
    o.sampling = c.sampling == 1   ? mrmesh::Sampling::Parametric
                 : c.sampling == 2 ? mrmesh::Sampling::Geometric
                                   : mrmesh::Sampling::Hybrid;
    o.maxLevel = c.max_level;
    o.featureAngleDegrees = c.feature_angle_degrees;
    if (c.name) o.name = c.name;
    if (c.progress)
        o.progress = [progress = c.progress, user = c.user](const std::string& stage) {
            return progress(user, stage.c_str()) != 0;
        };
    return true;
}

template <typename Real>
mrm_encode_result encodeC(const mrm_encode_options* options, const Real* positions, size_t vertexCount,
                          const uint32_t* indices, size_t triangleCount, mrm_encoding** out) {
    if (!out) return MRM_ENCODE_INVALID_ARGUMENT;
    *out = nullptr;
    auto* encoding = new (std::nothrow) mrm_encoding;
    if (!encoding) return MRM_ENCODE_OUT_OF_MEMORY;
    try {
        mrm_encode_options defaults;
        mrm_encode_options_init(&defaults);
        mrmesh::EncoderOptions o;
        std::string message;
        if (!translate(options ? *options : defaults, o, message))
            encoding->result = {mrmesh::EncoderStatus::InvalidArgument, message, {}, {}};
        else
            encoding->result = mrmesh::encode(positions, vertexCount, indices, triangleCount, o);
    } catch (...) { // only allocation can throw here: encode itself never does
        delete encoding;
        return MRM_ENCODE_OUT_OF_MEMORY;
    }
    *out = encoding;
    return cResult(encoding->result.status);
}

} // namespace

extern "C" {

const char* mrm_encode_result_name(int result) {
    switch (result) {
    case MRM_ENCODE_OK:
        return "MRM_ENCODE_OK";
    case MRM_ENCODE_INVALID_ARGUMENT:
        return "MRM_ENCODE_INVALID_ARGUMENT";
    case MRM_ENCODE_INVALID_MESH:
        return "MRM_ENCODE_INVALID_MESH";
    case MRM_ENCODE_CANNOT_ENCODE:
        return "MRM_ENCODE_CANNOT_ENCODE";
    case MRM_ENCODE_CANCELLED:
        return "MRM_ENCODE_CANCELLED";
    case MRM_ENCODE_OUT_OF_MEMORY:
        return "MRM_ENCODE_OUT_OF_MEMORY";
    case MRM_ENCODE_INTERNAL:
        return "MRM_ENCODE_INTERNAL";
    default:
        return "unknown";
    }
}

void mrm_encode_options_init(mrm_encode_options* options) {
    if (!options) return;
    const mrmesh::EncoderOptions d;
    *options = {};
    options->eps1 = d.eps1.value;
    options->eps1_percent = d.eps1.relative;
    options->eps2 = d.eps2.value;
    options->eps2_percent = d.eps2.relative;
    options->max_level = d.maxLevel;
    options->feature_angle_degrees = d.featureAngleDegrees;
}

mrm_encode_result mrm_encode(const mrm_encode_options* options, const double* positions, size_t vertex_count,
                             const uint32_t* indices, size_t triangle_count, mrm_encoding** out) {
    return encodeC(options, positions, vertex_count, indices, triangle_count, out);
}

mrm_encode_result mrm_encode_f32(const mrm_encode_options* options, const float* positions,
                                 size_t vertex_count, const uint32_t* indices, size_t triangle_count,
                                 mrm_encoding** out) {
    return encodeC(options, positions, vertex_count, indices, triangle_count, out);
}

const uint8_t* mrm_encoding_data(const mrm_encoding* e) {
    return e && !e->result.bytes.empty() ? e->result.bytes.data() : nullptr;
}

size_t mrm_encoding_size(const mrm_encoding* e) {
    return e ? e->result.bytes.size() : 0;
}

const char* mrm_encoding_message(const mrm_encoding* e) {
    return e ? e->result.message.c_str() : "";
}

mrm_encode_result mrm_encoding_stats(const mrm_encoding* e, mrm_encode_stats* out) {
    if (!e || !out || !e->result.ok()) return MRM_ENCODE_INVALID_ARGUMENT;
    const mrmesh::EncoderStats& s = e->result.stats;
    *out = {};
    out->input_faces = s.inputFaces;
    out->tiles = s.tiles;
    out->base_faces = s.baseFaces;
    out->base_vertices = s.baseVertices;
    out->level = s.level;
    out->remesh_faces = s.remeshFaces;
    out->coefficients = s.coefficients;
    out->coefficient_candidates = s.coefficientCandidates;
    out->faces = s.faces;
    out->vertices = s.vertices;
    out->bytes = s.bytes;
    out->diagonal = s.diagonal;
    out->eps1_requested = s.eps1Requested;
    out->eps1 = s.eps1;
    out->eps2 = s.eps2;
    out->eps2_achieved = s.eps2Achieved;
    out->eps_bound = s.errorBound;
    out->quantization_step = s.quantizationStep;
    out->quantization_error = s.quantizationError;
    out->checkpoints = uint32_t(s.checkpoints.size());
    const auto total = s.seconds.find("total");
    out->seconds_total = total == s.seconds.end() ? 0 : total->second;
    return MRM_ENCODE_OK;
}

void mrm_encoding_destroy(mrm_encoding* e) {
    delete e;
}

} // extern "C"
