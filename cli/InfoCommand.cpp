// mrmesh info IN.mrm: version, sizes per section and per level, the checkpoint table.
#include "cli/Command.h"
#include "frontend/Json.h"
#include "frontend/MrmInput.h"
#include "mesh/Error.h"
#include "mesh/MessageText.h"

#include <cstdio>
#include <memory>

namespace mrmesh::cli {

namespace {

struct InfoCommandOptions {
    std::string input;
    bool json = false;
};

int runInfo(const InfoCommandOptions& o, const Context&) {
    const format::MrmFile file = readMrmFile(o.input);
    const format::Header& h = file.header;
    const double diagonal = diagonalOf(h);
    const format::Vector<format::Checkpoint>& cps = file.checkpoints;
    const LevelSizes sizes = levelSizes(file);
    const char* wavelet = h.wavelet == format::Wavelet::Lifted ? "lifted" : "lazy";
    if (o.json) {
        std::printf("%s\n", infoJson(file).dump(2).c_str());
        return 0;
    }
    std::printf("%s: .mrm format version %u%s\n", o.input.c_str(), format::kFormatVersion,
                file.complete ? "" : " (partial file)");
    // The name is valid UTF-8 (the reader checks it) but may hold control characters.
    if (!file.name.empty()) std::printf("  name          %s\n", escapeForMessage(file.name).c_str());
    std::printf("  base complex  %u vertices, %u faces, %u component(s)\n", h.baseVertexCount,
                h.baseFaceCount, h.componentCount);
    std::printf("  levels        %d (%s wavelets), %llu coefficients, step %.6g\n", h.levels, wavelet,
                (unsigned long long)h.coefficientCount, h.baseStep);
    std::printf("  diagonal      %.6g; eps1 %.6g, eps2 requested %.6g\n", diagonal, h.epsilon1, h.epsilon2);
    std::printf("  sections:\n");
    for (const format::ChunkExtent& c : file.chunks)
        std::printf("    %-4s at %10llu  %10llu bytes\n", c.type.c_str(), (unsigned long long)c.offset,
                    (unsigned long long)c.bytes);
    std::printf("  levels:\n");
    for (int l = 0; l < h.levels; ++l)
        std::printf("    %2d  %10llu coefficients  %10llu bytes\n", l,
                    (unsigned long long)sizes.coefficients[std::size_t(l)],
                    (unsigned long long)sizes.bytes[std::size_t(l)]);
    std::printf("  checkpoints:\n    %4s %5s %12s %10s %10s %12s %14s %9s\n", "k", "level", "coefficients",
                "faces", "vertices", "bytes", "error bound", "% diag");
    for (std::size_t k = 0; k < cps.size(); ++k) {
        const format::Checkpoint& c = cps[k];
        std::printf("    %4zu %5d %12llu %10llu %10llu %12llu %14.6g %9.4f%s\n", k,
                    c.level == format::kNoLevel ? -1 : int(c.level), (unsigned long long)c.coefficients,
                    (unsigned long long)c.faces, (unsigned long long)c.vertices,
                    (unsigned long long)c.endOffset, c.errorBound, 100.0 * c.errorBound / diagonal,
                    k > file.reachedCheckpoint ? "  (not present)" : "");
    }
    return 0;
}

} // namespace

void addInfoCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<InfoCommandOptions>();
    CLI::App* cmd =
        app.add_subcommand("info", "Describe an .mrm file: sections, levels and the checkpoint table");
    cmd->add_option("input", o->input, "Input .mrm file")->required();
    cmd->add_flag("--json", o->json, "Print JSON");
    cmd->callback([o, &ctx] { ctx.exitCode = runInfo(*o, ctx); });
}

} // namespace mrmesh::cli
