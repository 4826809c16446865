#include "Error.h"

#include "mesh/MessageText.h"

namespace mrmesh {

Error::Error(ErrorKind kind, const std::string& message)
    : std::runtime_error(escapeForMessage(message)), kind_(kind) {}

std::string messageAtLine(const std::string& file, std::uint64_t line, const std::string& what) {
    return escapeForMessage(file + ": line " + std::to_string(line) + ": " + what);
}

void throwParseErrorAtByte(const std::string& file, std::uint64_t byteOffset, const std::string& what) {
    throw Error(ErrorKind::Parse, file + ": byte " + std::to_string(byteOffset) + ": " + what);
}

void throwParseErrorAtLine(const std::string& file, std::uint64_t line, const std::string& what) {
    throw Error(ErrorKind::Parse, messageAtLine(file, line, what));
}

void throwParseError(const std::string& file, const std::string& what) {
    throw Error(ErrorKind::Parse, file + ": " + what);
}

void throwIoError(const std::string& file, const std::string& what) {
    throw Error(ErrorKind::Io, file + ": " + what);
}

void throwMeshError(const std::string& what) {
    throw Error(ErrorKind::Mesh, what);
}

} // namespace mrmesh
