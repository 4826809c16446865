// mrmesh encode IN OUT.mrm: clean, remesh (Eck et al. §3-7), analyse and compress (App. A).
#include "cli/Command.h"
#include "cli/EncoderInput.h"
#include "cli/FeatureAngleOption.h"
#include "cli/MrmInput.h"
#include "cli/PeakMemory.h"
#include "cli/Progress.h"
#include "cli/SamplingOption.h"
#include "cli/Tolerance.h"
#include "codec/encode/EncodeMesh.h"
#include "convert/MeshIO.h"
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
    std::string statsPath;
};

int runEncode(const EncodeCommandOptions& o, const Context& ctx) {
    Tolerance eps1 = parseTolerance(o.eps1, "--eps1"), eps2 = parseTolerance(o.eps2, "--eps2");
    EncodeOptions options;
    if (o.wavelet == "lifted")
        options.progressive.wavelet = format::Wavelet::Lifted;
    else if (o.wavelet == "lazy")
        options.progressive.wavelet = format::Wavelet::Lazy;
    else
        throw Error(ErrorKind::Usage, "--wavelet: '" + o.wavelet + "' is not lifted or lazy");
    if (o.maxLevel < 0 || o.maxLevel > 12)
        throw Error(ErrorKind::Usage, "--max-level must be between 0 and 12");
    options.remesh.maxLevel = o.maxLevel;
    options.remesh.refinement.featureAngle = parseFeatureAngle(o.featureAngle);
    options.remesh.resampling.strategy = parseSampling(o.sampling);

    Progress progress(ctx.quiet);
    EncoderInput input = readEncoderInput(o.input, progress, ctx.quiet);
    const TriangleMesh& mesh = input.mesh;
    const double diagonal = input.diagonal, cleanSeconds = input.cleanSeconds;
    options.remesh.epsilon1 = eps1.absolute(diagonal);
    options.compression.epsilon2 = eps2.absolute(diagonal);
    if (!(options.remesh.epsilon1 > 0)) throw Error(ErrorKind::Usage, "--eps1 must be positive");
    if (!(options.compression.epsilon2 > 0)) throw Error(ErrorKind::Usage, "--eps2 must be positive");
    options.name = std::filesystem::path(o.input).filename().string();

    EncodeResult r = encodeMesh(mesh, options, [&](const std::string& name) { progress.stage(name); });
    progress.stage("writing " + o.output);
    writeFileBytes(o.output, r.bytes);
    progress.done();

    const format::Checkpoint& last = r.file.checkpoints.back();
    if (!o.statsPath.empty()) {
        nlohmann::json j;
        j["input"] = o.input;
        j["input_faces"] = mesh.triangles.size();
        j["tiles"] = r.remesh.base.stats.tiles;
        j["base_faces"] = r.file.header.baseFaceCount;
        j["base_vertices"] = r.file.header.baseVertexCount;
        j["level"] = r.file.header.levels;
        j["remesh_faces"] = r.remesh.remesh.mesh.triangles.size();
        j["wavelet"] = o.wavelet;
        j["sampling"] = o.sampling;
        j["coefficients"] = r.file.header.coefficientCount;
        j["coefficient_candidates"] = r.compression.candidates;
        j["faces"] = last.faces;
        j["vertices"] = last.vertices;
        j["bytes"] = r.bytes.size();
        j["diagonal"] = diagonal;
        j["eps1_requested"] = options.remesh.epsilon1;
        j["eps1"] = r.file.header.epsilon1;
        j["eps2"] = options.compression.epsilon2;
        j["eps2_achieved"] = r.compression.error;
        j["eps_bound"] = last.errorBound;
        j["quantization_step"] = r.compression.step;
        j["quantization_error"] = r.compression.quantizationError;
        j["checkpoints"] = checkpointsJson(r.file.checkpoints);
        nlohmann::json seconds;
        seconds["clean"] = cleanSeconds;
        for (const auto& [name, s] : r.remesh.seconds) seconds["remesh_" + name] = s;
        for (const auto& [name, s] : r.seconds) seconds[name] = s;
        seconds["total"] = r.seconds.at("total") + cleanSeconds;
        j["seconds"] = seconds;
        j["peak_memory_bytes"] = peakMemoryBytes();
        std::ofstream f(o.statsPath);
        f << j.dump(2) << "\n";
        if (!f) throwIoError(o.statsPath, "write failed");
    }
    if (!ctx.quiet)
        std::fprintf(stderr,
                     "%s: %zu bytes; %u base faces, level %d, %llu coefficients, %llu faces; bound %.6g "
                     "(%.4g%% of diagonal) = eps1 %.6g + %.6g\n",
                     o.output.c_str(), r.bytes.size(), r.file.header.baseFaceCount, r.file.header.levels,
                     (unsigned long long)r.file.header.coefficientCount, (unsigned long long)last.faces,
                     last.errorBound, 100.0 * last.errorBound / diagonal, r.file.header.epsilon1,
                     last.errorBound - r.file.header.epsilon1);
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
    cmd->add_option("--stats", o->statsPath, "Write statistics as JSON to this file");
    cmd->callback([o, &ctx] { ctx.exitCode = runEncode(*o, ctx); });
}

} // namespace mrmesh::cli
