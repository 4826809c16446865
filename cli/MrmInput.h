// Reading and describing .mrm files for the CLI: format errors become Error(Parse) (exit 2).
#pragma once

#include "codec/decode/Decoder.h"
#include "format/MrmFile.h"
#include "format/Status.h"
#include "mesh/TriangleMesh.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace mrmesh::cli {

// byteLimit: read only that prefix of the file (a partly received stream).
format::MrmFile readMrmFile(const std::string& path, std::uint64_t byteLimit = ~0ull);

double diagonalOf(const format::Header& h);

// The checkpoint table as `info --json` and `encode --stats` print it.
nlohmann::json checkpointsJson(const format::Vector<format::Checkpoint>& checkpoints);

// A Status as a user reads it: what went wrong in words, then the reader's details.
std::string describeStatus(const format::Status& s);

// Which level of detail to decode, as `decode` and `render` take it on the command line.
struct LodChoice {
    std::optional<int> level;
    std::optional<std::string> tolerance; // absolute, or % of the diagonal
    std::optional<std::uint64_t> faces;
};
// Adds --level, --tolerance and --faces (mutually exclusive); returns them in that order.
std::array<CLI::Option*, 3> addLodOptions(CLI::App& cmd, LodChoice& choice);
// The request for `choice` (LodMode::Complete when nothing is chosen); Error(Usage) for a bad
// tolerance.
decode::LodRequest lodRequest(const LodChoice& choice, double diagonal);
// decoder.prepare() with the CLI's errors: Error(Mesh) for a request the file cannot meet or a
// decoder limit, Error(Parse) naming `path` otherwise.
void prepareLod(decode::LodDecoder& decoder, const format::MrmFile& file, const decode::LodRequest& request,
                const decode::DecodeOptions& options, const std::string& path);
// The prepared level of detail as a mesh (double positions, as decoded).
TriangleMesh decodedMesh(const decode::LodDecoder& decoder);

} // namespace mrmesh::cli
