// mrmesh encode IN OUT.mrm: clean, remesh (Eck et al. §3-7), analyse and compress (App. A).
#include "api/EncodePipeline.h"
#include "api/OptionText.h"
#include "cli/Command.h"
#include "cli/EncoderInput.h"
#include "cli/FeatureAngleOption.h"
#include "cli/PeakMemory.h"
#include "cli/Progress.h"
#include "convert/MeshIO.h"
#include "frontend/Json.h"
#include "mesh/Error.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

namespace mrmesh::cli {

namespace {

struct EncodeCommandOptions {
    std::string input, output;
    std::string eps1 = "0.5%", eps2 = "0.7%";
    std::string wavelet = "lifted";
    std::string sampling = "hybrid";
    int maxLevel = 7;
    std::string featureAngle = "off";
    std::string creaseAngle = "off";
    std::string knots = "fit";
    std::string statsPath;
};

int runEncode(const EncodeCommandOptions& o, const Context& ctx) {
    const OptionNames names{"--eps1", "--eps2", "--max-level", "--feature-angle"};
    EncoderOptions options;
    options.eps1 = parseTolerance(o.eps1, names.eps1);
    options.eps2 = parseTolerance(o.eps2, names.eps2);
    options.wavelet = parseWavelet(o.wavelet, "--wavelet");
    options.maxLevel = o.maxLevel;
    options.featureAngleDegrees = parseFeatureAngle(o.featureAngle, names.featureAngle);
    options.creaseAngleDegrees = parseFeatureAngle(o.creaseAngle, "--crease-angle");
    options.fitKnots = parseKnotFitting(o.knots, "--knots");
    options.sampling = parseSampling(o.sampling, "--sampling");
    checkEncoderOptions(options, names);

    Progress progress(ctx.quiet);
    const EncoderInput input = readEncoderInput(o.input, progress, ctx.quiet);
    options.name = std::filesystem::path(o.input).filename().string();
    options.progress = [&](const std::string& name) {
        progress.stage(name);
        return true;
    };
    const EncodedMesh r = encodePrepared(input, options, names);
    progress.stage("writing " + o.output);
    writeFileBytes(o.output, r.bytes);
    progress.done();

    const EncoderStats& s = r.stats;
    if (!o.statsPath.empty()) {
        nlohmann::json j = encodeStatsJson(s);
        j["input"] = o.input;
        j["peak_memory_bytes"] = peakMemoryBytes();
        std::ofstream f(o.statsPath);
        f << j.dump(2) << "\n";
        if (!f) throwIoError(o.statsPath, "write failed");
    }
    if (!ctx.quiet)
        std::fprintf(stderr,
                     "%s: %zu bytes; %u base faces, level %d, %llu coefficients, %llu faces; bound %.6g "
                     "(%.4g%% of diagonal) = eps1 %.6g + %.6g\n",
                     o.output.c_str(), r.bytes.size(), s.baseFaces, s.level,
                     (unsigned long long)s.coefficients, (unsigned long long)s.faces, s.errorBound,
                     100.0 * s.errorBound / s.diagonal, s.eps1, s.errorBound - s.eps1);
    if (!ctx.quiet && s.trivialBase)
        std::fprintf(stderr, "%s: one level: the input is its own base complex (%s)\n", o.output.c_str(),
                     s.fallbackReason.c_str());
    return 0;
}

} // namespace

void addEncodeCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<EncodeCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "encode",
        "Encode a mesh as .mrm: remesh within eps1, then L-infinity wavelet compression within eps2.\n"
        "Every point of any decoded checkpoint is within its stored bound (<= eps1 + eps2) of the input.");
    cmd->add_option("input", o->input, kEncoderInputHelp)->required();
    cmd->add_option("output", o->output, "Output .mrm file")->required();
    cmd->add_option("--eps1", o->eps1, "Remeshing tolerance: absolute, or % of the bounding-box diagonal")
        ->default_str("0.5%");
    cmd->add_option("--eps2", o->eps2, "Compression tolerance: absolute, or % of the diagonal")
        ->default_str("0.7%");
    cmd->add_option("--wavelet", o->wavelet, "Wavelet family: lifted (Lounsbery) or lazy")
        ->default_str("lifted");
    cmd->add_option("--sampling", o->sampling, "Knot placement of the remesh: hybrid, param or geom")
        ->default_str("hybrid");
    cmd->add_option("--max-level", o->maxLevel, "Highest subdivision level J to try")->default_str("7");
    cmd->add_option("--feature-angle", o->featureAngle, kFeatureAngleHelp)->default_str("off");
    cmd->add_option("--crease-angle", o->creaseAngle, kCreaseAngleHelp)->default_str("off");
    cmd->add_option("--knots", o->knots, kKnotsHelp)->default_str("fit");
    cmd->add_option("--stats", o->statsPath, "Write statistics as JSON to this file");
    cmd->callback([o, &ctx] { ctx.exitCode = runEncode(*o, ctx); });
}

} // namespace mrmesh::cli
