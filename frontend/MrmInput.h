// Reading .mrm files and decoding a level of detail as the front ends do (cli/, python/): format
// errors become Error(Parse), a request the file cannot meet Error(Mesh).
#pragma once

#include "codec/decode/Decoder.h"
#include "format/MrmFile.h"
#include "format/Status.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <optional>
#include <string>

namespace mrmesh {

// byteLimit: read only that prefix of the file (a partly received stream).
format::MrmFile readMrmFile(const std::string& path, std::uint64_t byteLimit = ~0ull);
// The same for bytes in memory; `name` stands for the file in messages.
format::MrmFile parseMrmBytes(const std::uint8_t* data, std::size_t size, const std::string& name);

double diagonalOf(const format::Header& h);

// A Status as a user reads it: what went wrong in words, then the reader's details.
std::string describeStatus(const format::Status& s);

// Which level of detail to decode, as `decode` and `render` take it on the command line and
// Python's mrmesh.decode as arguments.
struct LodChoice {
    std::optional<int> level;
    std::optional<std::string> tolerance; // absolute, or % of the diagonal
    std::optional<std::uint64_t> faces;
};
// The request for `choice` (LodMode::Complete when nothing is chosen); Error(Usage) for a bad
// tolerance, naming it `toleranceName`.
decode::LodRequest lodRequest(const LodChoice& choice, double diagonal,
                              const std::string& toleranceName = "--tolerance");
// decoder.prepare() with the CLI's errors: Error(Mesh) for a request the file cannot meet or a
// decoder limit, Error(Parse) naming `path` otherwise.
void prepareLod(decode::LodDecoder& decoder, const format::MrmFile& file, const decode::LodRequest& request,
                const decode::DecodeOptions& options, const std::string& path);
// The prepared level of detail as a mesh (double positions, as decoded).
TriangleMesh decodedMesh(const decode::LodDecoder& decoder);

} // namespace mrmesh
