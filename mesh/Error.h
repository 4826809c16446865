// Errors of the mesh pipeline (importers, cleaning, encoder). They are C++ exceptions inside
// the library; the CLI maps each kind to its exit code. The decoder core does not use them.
// Messages often quote the input (tokens, names, a JSON parser's excerpt), so every message
// is escaped (mesh/MessageText.h) here, once for all the places that build one.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace mrmesh {

enum class ErrorKind {
    Usage, // bad arguments: exit 2
    Io,    // a file cannot be opened, read or written: exit 2
    Parse, // a file is malformed, truncated or hostile: exit 2
    Mesh,  // the mesh was read but cannot be processed: exit 1
};

class Error : public std::runtime_error {
  public:
    Error(ErrorKind kind, const std::string& message);
    ErrorKind kind() const { return kind_; }
    int exitCode() const { return kind_ == ErrorKind::Mesh ? 1 : 2; }

  private:
    ErrorKind kind_;
};

// "FILE: byte N: WHAT" — a parse error that says where.
[[noreturn]] void throwParseErrorAtByte(const std::string& file, std::uint64_t byteOffset,
                                        const std::string& what);
// "FILE: line N: WHAT", escaped: also the form of the readers' warnings, which are no Error.
std::string messageAtLine(const std::string& file, std::uint64_t line, const std::string& what);
// "FILE: line N: WHAT"
[[noreturn]] void throwParseErrorAtLine(const std::string& file, std::uint64_t line, const std::string& what);
// "FILE: WHAT"
[[noreturn]] void throwParseError(const std::string& file, const std::string& what);
[[noreturn]] void throwIoError(const std::string& file, const std::string& what);
[[noreturn]] void throwMeshError(const std::string& what);

} // namespace mrmesh
