// Reading and describing .mrm files for the CLI: format errors become Error(Parse) (exit 2).
#pragma once

#include "format/MrmFile.h"
#include "format/Status.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace mrmesh::cli {

// byteLimit: read only that prefix of the file (a partly received stream).
format::MrmFile readMrmFile(const std::string& path, std::uint64_t byteLimit = ~0ull);

double diagonalOf(const format::Header& h);

// The checkpoint table as `info --json` and `encode --stats` print it.
nlohmann::json checkpointsJson(const format::Vector<format::Checkpoint>& checkpoints);

// A Status as a user reads it: what went wrong in words, then the reader's details.
std::string describeStatus(const format::Status& s);

} // namespace mrmesh::cli
