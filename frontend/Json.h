// The JSON of `mrmesh info --json` and `mrmesh encode --stats`, which the Python module also
// returns (as dicts): one definition of their keys.
#pragma once

#include "format/MrmFile.h"

#include <mrmesh/encoder.h>

#include <nlohmann/json.hpp>

#include <vector>

namespace mrmesh {

nlohmann::json checkpointsJson(const std::vector<EncoderCheckpoint>& checkpoints);
// `info --json`.
nlohmann::json infoJson(const format::MrmFile& file);
// `encode --stats` but for "input" (the path) and "peak_memory_bytes" (of the process),
// which the CLI adds.
nlohmann::json encodeStatsJson(const EncoderStats& stats);

// Bytes and coefficients per level (segments of one level added up), as `info` lists them.
struct LevelSizes {
    std::vector<std::uint64_t> bytes, coefficients;
};
LevelSizes levelSizes(const format::MrmFile& file);

} // namespace mrmesh
