// mrmesh::encode (<mrmesh/encoder.h>): caller arrays into the CLI's pipeline, every failure
// into a status and a message.
#include "api/EncodePipeline.h"
#include "api/EncoderInput.h"
#include "mesh/Error.h"

#include <mrmesh/encoder.h>

#include <new>

namespace mrmesh {

const char* encoderStatusName(EncoderStatus status) {
    switch (status) {
    case EncoderStatus::Ok:
        return "Ok";
    case EncoderStatus::InvalidArgument:
        return "InvalidArgument";
    case EncoderStatus::InvalidMesh:
        return "InvalidMesh";
    case EncoderStatus::CannotEncode:
        return "CannotEncode";
    case EncoderStatus::Cancelled:
        return "Cancelled";
    case EncoderStatus::OutOfMemory:
        return "OutOfMemory";
    case EncoderStatus::Internal:
        return "Internal";
    }
    return "unknown";
}

namespace {

EncoderResult failure(EncoderStatus status, const std::string& message) {
    EncoderResult r;
    r.status = status;
    r.message = message;
    return r;
}

template <typename Real>
EncoderResult encodeArrays(const Real* positions, std::size_t vertexCount, const std::uint32_t* indices,
                           std::size_t triangleCount, const EncoderOptions& options) {
    const OptionNames names;
    // Error(Mesh) from cleaning is the input's fault, from the encoder the tolerance's.
    bool cleaning = false;
    try {
        checkEncoderOptions(options, names);
        if ((vertexCount > 0 && !positions) || (triangleCount > 0 && !indices))
            return failure(EncoderStatus::InvalidArgument,
                           "positions or indices is null with a non-zero count");
        if (vertexCount > kInvalidId)
            return failure(EncoderStatus::InvalidArgument, "more than 2^32 - 1 vertices");
        TriangleMesh raw;
        raw.positions.resize(vertexCount);
        for (std::size_t v = 0; v < vertexCount; ++v)
            raw.positions[v] = {double(positions[3 * v]), double(positions[3 * v + 1]),
                                double(positions[3 * v + 2])};
        raw.triangles.resize(triangleCount);
        for (std::size_t f = 0; f < triangleCount; ++f)
            raw.triangles[f] = {indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]};
        announceStage(options, "cleaning");
        cleaning = true;
        const EncoderInput input = prepareEncoderInput(raw, "input");
        cleaning = false;
        EncodedMesh encoded = encodePrepared(input, options, names);
        EncoderResult r;
        r.bytes = std::move(encoded.bytes);
        r.stats = std::move(encoded.stats);
        return r;
    } catch (const EncodeCancelled& e) {
        return failure(EncoderStatus::Cancelled, e.what());
    } catch (const Error& e) {
        switch (e.kind()) {
        case ErrorKind::Usage:
            return failure(EncoderStatus::InvalidArgument, e.what());
        case ErrorKind::Mesh:
            return failure(cleaning ? EncoderStatus::InvalidMesh : EncoderStatus::CannotEncode, e.what());
        case ErrorKind::Io:
        case ErrorKind::Parse:
            break;
        }
        return failure(EncoderStatus::Internal, e.what());
    } catch (const std::bad_alloc&) {
        return failure(EncoderStatus::OutOfMemory, "out of memory");
    } catch (const std::exception& e) {
        return failure(EncoderStatus::Internal, std::string("internal error: ") + e.what());
    } catch (...) {
        return failure(EncoderStatus::Internal, "internal error");
    }
}

} // namespace

EncoderResult encode(const double* positions, std::size_t vertexCount, const std::uint32_t* indices,
                     std::size_t triangleCount, const EncoderOptions& options) {
    return encodeArrays(positions, vertexCount, indices, triangleCount, options);
}

EncoderResult encode(const float* positions, std::size_t vertexCount, const std::uint32_t* indices,
                     std::size_t triangleCount, const EncoderOptions& options) {
    return encodeArrays(positions, vertexCount, indices, triangleCount, options);
}

} // namespace mrmesh
