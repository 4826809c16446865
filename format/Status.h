// Errors of the decoder core, returned rather than thrown: the core sits behind a C API and
// must not let exceptions escape.
#pragma once

#include <new>
#include <stdexcept>
#include <string>
#include <utility>

namespace mrmesh::format {

enum class StatusCode {
    Ok = 0,
    Truncated,          // data ended before anything decodable (no checkpoint reached)
    BadSignature,       // not an .mrm stream
    UnsupportedVersion, // version 0 or newer than this decoder
    UnsupportedChunk,   // unknown critical chunk
    ChecksumMismatch,   // a chunk's CRC-32 differs
    Invalid,            // any other rule of spec §13
    LimitExceeded,      // valid, but beyond a limit of spec §13 or of the caller
    BadRequest,         // the caller asked for something the file cannot give
};

struct Status {
    StatusCode code = StatusCode::Ok;
    std::string message;

    bool ok() const { return code == StatusCode::Ok; }
    static Status success() { return {}; }
    static Status failure(StatusCode c, std::string m) { return {c, std::move(m)}; }
};

const char* statusCodeName(StatusCode code);

// Runs f (which returns a Status) and turns what it throws into one: the core throws only for
// memory, so that is LimitExceeded; anything else is a bug reported as Invalid, never an
// exception across the API. `during` names the operation ("reading", "writing", ...).
template <class F> Status catchingExceptions(const char* during, F&& f) {
    try {
        return f();
    } catch (const std::bad_alloc&) {
        return Status::failure(StatusCode::LimitExceeded, std::string("out of memory while ") + during);
    } catch (const std::length_error&) {
        return Status::failure(StatusCode::LimitExceeded, "a buffer would exceed the address space");
    } catch (...) {
        return Status::failure(StatusCode::Invalid, std::string("unexpected exception while ") + during);
    }
}

} // namespace mrmesh::format
