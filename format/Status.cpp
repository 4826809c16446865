#include "format/Status.h"

namespace mrmesh::format {

const char* statusCodeName(StatusCode code) {
    switch (code) {
    case StatusCode::Ok:
        return "Ok";
    case StatusCode::Truncated:
        return "Truncated";
    case StatusCode::BadSignature:
        return "BadSignature";
    case StatusCode::UnsupportedVersion:
        return "UnsupportedVersion";
    case StatusCode::UnsupportedChunk:
        return "UnsupportedChunk";
    case StatusCode::ChecksumMismatch:
        return "ChecksumMismatch";
    case StatusCode::Invalid:
        return "Invalid";
    case StatusCode::LimitExceeded:
        return "LimitExceeded";
    case StatusCode::BadRequest:
        return "BadRequest";
    }
    return "Unknown"; // a value cast from an integer the enum does not name
}

} // namespace mrmesh::format
