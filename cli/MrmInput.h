// The .mrm side of the CLI: what frontend/MrmInput.h reads and decodes, plus the level-of-detail
// options of `decode` and `render`.
#pragma once

#include "frontend/MrmInput.h"

#include <CLI/CLI.hpp>

#include <array>

namespace mrmesh::cli {

// Adds --level, --tolerance and --faces (mutually exclusive); returns them in that order.
std::array<CLI::Option*, 3> addLodOptions(CLI::App& cmd, LodChoice& choice);

} // namespace mrmesh::cli
