// How the `mrmesh` subcommands plug into main.cpp: each file adds one subcommand whose
// callback sets ctx.exitCode (0 success, 1 mesh cannot be processed, 2 usage/I/O/parse).
#pragma once

#include <CLI/CLI.hpp>

namespace mrmesh::cli {

struct Context {
    bool quiet = false;
    int exitCode = 0;
};

void addCheckCommand(CLI::App& app, Context& ctx);
void addConvertCommand(CLI::App& app, Context& ctx);
void addCompareCommand(CLI::App& app, Context& ctx);
void addRemeshCommand(CLI::App& app, Context& ctx);
void addEncodeCommand(CLI::App& app, Context& ctx);
void addDecodeCommand(CLI::App& app, Context& ctx);
void addInfoCommand(CLI::App& app, Context& ctx);
void addExportCommand(CLI::App& app, Context& ctx);
void addRenderCommand(CLI::App& app, Context& ctx);
void addSheetCommand(CLI::App& app, Context& ctx);

} // namespace mrmesh::cli
