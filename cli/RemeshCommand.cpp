// mrmesh remesh IN OUT: Eck et al. §3-7, a subdivision-connectivity remesh within ε1.
#include "api/OptionText.h"
#include "cli/Command.h"
#include "cli/DebugStages.h"
#include "cli/EncoderInput.h"
#include "cli/FeatureAngleOption.h"
#include "cli/PeakMemory.h"
#include "cli/Progress.h"
#include "codec/encode/remesh/Remesher.h"
#include "convert/MeshIO.h"
#include "convert/MeshWriters.h"
#include "mesh/Error.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

namespace mrmesh::cli {

namespace {

struct RemeshCommandOptions {
    std::string input, output;
    std::string eps1 = "0.5%";
    std::string sampling = "hybrid";
    int maxLevel = 7;
    std::string featureAngle = "off";
    std::string creaseAngle = "off";
    std::string knots = "fit";
    std::string statsPath, debugDir;
};

void writeDebugStages(const std::string& dir, const RemeshResult& r) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throwIoError(dir, "cannot create directory: " + ec.message());
    for (const DebugStage& stage : debugStages(r))
        writeFileBytes((fs::path(dir) / stage.file).string(), encodeColoredPly(stage.mesh));
}

int runRemesh(const RemeshCommandOptions& o, const Context& ctx) {
    if (!canWriteMeshFormat(meshFormatFromPath(o.output)))
        throw Error(ErrorKind::Usage,
                    o.output + ": cannot write this format (write .obj .ply .off .drc .glb .gltf)");
    Tolerance eps1 = parseTolerance(o.eps1, "--eps1");
    RemeshOptions options;
    options.resampling.strategy = samplingStrategy(parseSampling(o.sampling, "--sampling"));
    if (o.maxLevel < 0 || o.maxLevel > 12)
        throw Error(ErrorKind::Usage, "--max-level must be between 0 and 12");
    options.maxLevel = o.maxLevel;
    options.refinement.featureAngle =
        featureAngleRadians(parseFeatureAngle(o.featureAngle, "--feature-angle"));
    options.base.creaseAngle = featureAngleRadians(parseFeatureAngle(o.creaseAngle, "--crease-angle"));
    if (!parseKnotFitting(o.knots, "--knots")) options.fitting.maxRounds = 0;

    Progress progress(ctx.quiet);
    EncoderInput input = readEncoderInput(o.input, progress, ctx.quiet);
    const TriangleMesh& mesh = input.mesh;
    const double diagonal = input.diagonal;
    options.epsilon1 = eps1.absolute(diagonal);
    if (!(options.epsilon1 > 0)) throw Error(ErrorKind::Usage, "--eps1 must be positive");

    RemeshResult r = remeshMesh(mesh, options, [&](const std::string& name) { progress.stage(name); });
    progress.stage("writing " + o.output);
    writeMeshFile(o.output, r.remesh.mesh);
    if (!o.debugDir.empty()) {
        progress.stage("writing debug stages to " + o.debugDir);
        writeDebugStages(o.debugDir, r);
    }
    progress.done();

    const BaseComplexStats& bs = r.base.stats;
    if (!o.statsPath.empty()) {
        nlohmann::json j;
        j["input"] = o.input;
        j["input_faces"] = mesh.triangles.size();
        j["tiles"] = bs.tiles;
        j["base_faces"] = r.base.parametrization.base.faces.size();
        j["base_vertices"] = r.base.parametrization.base.vertexCount();
        j["level"] = r.remesh.level();
        j["remesh_faces"] = r.remesh.mesh.triangles.size();
        j["remesh_vertices"] = r.remesh.mesh.positions.size();
        j["eps1_requested"] = options.epsilon1;
        j["eps1_achieved"] = r.error.maxError;
        j["error_per_level"] = r.errorPerLevel;
        j["diagonal"] = diagonal;
        j["sampling"] = o.sampling;
        j["refinement_levels"] = bs.refinementLevels;
        j["straightened_edges"] = bs.straightened;
        j["straightening_skipped"] = bs.straighteningSkipped;
        j["harmonic_maps"] = bs.harmonicMaps;
        j["weight_fallbacks"] = bs.weightFallbacks;
        j["used_trivial_base"] = bs.usedTrivial;
        if (bs.usedTrivial) j["fallback_reason"] = bs.fallbackReason;
        if (options.base.creaseAngle > 0) {
            j["creases"] = {{"aligned", bs.creasesAligned},
                            {"edges", bs.creaseEdges},
                            {"edges_pruned", bs.creaseEdgesPruned},
                            {"seam_edges", bs.creaseSeamEdges},
                            {"corners", bs.creaseCorners},
                            {"sheets", bs.creaseSheets},
                            {"trivial_sheets", bs.creaseTrivialSheets},
                            {"polygon_sheets", bs.creasePolygonSheets},
                            {"points_copied", bs.creasePointsInserted},
                            {"base_vertices_added", bs.creaseBaseVerticesAdded}};
            if (!bs.creasesAligned) j["creases"]["fallback_reason"] = bs.creaseFallbackReason;
        }
        if (r.refinement.used) {
            const RemeshRefinementReport& rr = r.refinement;
            j["refinement"] = {{"target_level", rr.targetLevel},
                               {"target_level_raised", rr.targetRaised},
                               {"rounds", rr.rounds},
                               {"base_faces_before", rr.baseFacesBefore},
                               {"edges_split", rr.stats.edgesSplit},
                               {"splits_skipped", rr.stats.splitsSkipped},
                               {"corners_made_base_vertices", rr.stats.verticesInserted},
                               {"regions_remapped", rr.stats.regionsRemapped},
                               {"worst_error_per_round", rr.worstErrorPerRound}};
        }
        j["error_points_evaluated"] = r.error.pointsEvaluated;
        j["knot_fitting_rounds"] = r.knotFittingRounds;
        AreaSpread spread = triangleAreaSpread(r.remesh.mesh);
        j["area_spread"] = {{"min_over_mean", spread.min},
                            {"max_over_mean", spread.max},
                            {"stddev_over_mean", spread.stddev}};
        nlohmann::json seconds;
        for (const auto& [name, s] : r.seconds) seconds[name] = s;
        j["seconds"] = seconds;
        j["peak_memory_bytes"] = peakMemoryBytes();
        std::ofstream f(o.statsPath);
        f << j.dump(2) << "\n";
        if (!f) throwIoError(o.statsPath, "write failed");
    }
    if (!ctx.quiet) {
        std::fprintf(stderr,
                     "%s: %u tiles, %zu base faces, level %d, %zu faces; error %.6g <= eps1 %.6g (%.4g%% of "
                     "diagonal)%s\n",
                     o.output.c_str(), bs.tiles, r.base.parametrization.base.faces.size(), r.remesh.level(),
                     r.remesh.mesh.triangles.size(), r.error.maxError, options.epsilon1,
                     100.0 * r.error.maxError / diagonal,
                     bs.usedTrivial ? " [trivial base: original mesh]" : "");
    }
    return 0;
}

} // namespace

void addRemeshCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<RemeshCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "remesh",
        "Remesh to subdivision connectivity within eps1 (Eck et al. 1995, sections 3-7).\n"
        "OUT is the remesh M^J (.obj .ply .off); its L-infinity distance to the cleaned input is at\n"
        "most eps1, measured exactly over the overlay of both meshes.");
    cmd->add_option("input", o->input, kEncoderInputHelp)->required();
    cmd->add_option("output", o->output, "Remesh output file")->required();
    cmd->add_option("--eps1", o->eps1, "Remeshing tolerance: absolute, or % of the bounding-box diagonal")
        ->default_str("0.5%");
    cmd->add_option("--sampling", o->sampling, "Knot placement: hybrid, param or geom")
        ->default_str("hybrid");
    cmd->add_option("--max-level", o->maxLevel, "Highest subdivision level J to try")->default_str("7");
    cmd->add_option("--feature-angle", o->featureAngle, kFeatureAngleHelp)->default_str("off");
    cmd->add_option("--crease-angle", o->creaseAngle, kCreaseAngleHelp)->default_str("off");
    cmd->add_option("--knots", o->knots, kKnotsHelp)->default_str("fit");
    cmd->add_option("--stats", o->statsPath, "Write statistics as JSON to this file");
    cmd->add_option("--debug-dir", o->debugDir, "Write the stages as coloured PLY meshes into this folder");
    cmd->callback([o, &ctx] { ctx.exitCode = runRemesh(*o, ctx); });
}

} // namespace mrmesh::cli
