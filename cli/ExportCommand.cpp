// mrmesh export IN.mrm OUT.glb|OUT.gltf --lods ...: a chain of levels of detail from one .mrm
// file as one glTF with MSFT_lod, for engines that switch discrete LODs by screen coverage.
#include "api/OptionText.h"
#include "cli/Command.h"
#include "cli/GltfLevel.h"
#include "cli/MrmInput.h"
#include "codec/decode/Decoder.h"
#include "convert/GltfWriter.h"
#include "convert/MeshIO.h"
#include "mesh/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

namespace mrmesh::cli {

namespace {

constexpr int kMaxLods = 32; // far more than any LOD chain needs; keeps a typo from decoding 10^6 LODs

struct ExportOptions {
    std::string input, output, lods;
    bool draco = false;
    double dracoFraction = 0.1;
    std::string uv = "none";
};

// "--lods N": a plain positive integer of at most kMaxLods is a count; anything else is a
// comma-separated list of tolerances (to give one absolute tolerance, write it as "3.0").
std::vector<double> lodTolerances(const std::string& spec, const format::MrmFile& file, double diagonal) {
    const bool count = !spec.empty() && spec.size() <= 3 &&
                       std::all_of(spec.begin(), spec.end(), [](char c) { return c >= '0' && c <= '9'; });
    std::vector<double> tolerances;
    if (count) {
        const int n = std::stoi(spec);
        if (n < 1 || n > kMaxLods)
            throw Error(ErrorKind::Usage,
                        "--lods: a count must be between 1 and " + std::to_string(kMaxLods));
        // Geometric spacing between the coarsest (base complex) and finest reached
        // checkpoint bounds: equal ratios of error are equal steps in screen size.
        const double coarse = file.checkpoints.front().errorBound;
        double fine = file.checkpoints[file.reachedCheckpoint].errorBound;
        if (!(fine > 0)) { // an exact finest level: space down to the smallest positive bound
            fine = 0;
            for (std::uint32_t k = 0; k <= file.reachedCheckpoint; ++k) {
                const double b = file.checkpoints[k].errorBound;
                if (b > 0 && (fine == 0 || b < fine)) fine = b;
            }
        }
        for (int i = 0; i < n; ++i) {
            const double t = n == 1 ? 0.0 : double(i) / double(n - 1);
            tolerances.push_back(fine > 0 && coarse > 0 ? fine * std::pow(coarse / fine, t) : coarse);
        }
        // Rounding of pow() must not push a tolerance just below the bound it aims at.
        for (double& t : tolerances) t *= 1 + 1e-12;
        return tolerances;
    }
    std::size_t start = 0;
    while (start <= spec.size()) {
        std::size_t comma = spec.find(',', start);
        if (comma == std::string::npos) comma = spec.size();
        tolerances.push_back(parseTolerance(spec.substr(start, comma - start), "--lods").absolute(diagonal));
        start = comma + 1;
    }
    if (tolerances.size() > std::size_t(kMaxLods))
        throw Error(ErrorKind::Usage, "--lods: at most " + std::to_string(kMaxLods) + " levels");
    return tolerances;
}

int runExport(const ExportOptions& o, const Context& ctx) {
    const MeshFileFormat outFormat = meshFormatFromPath(o.output);
    if (outFormat != MeshFileFormat::Glb && outFormat != MeshFileFormat::Gltf)
        throw Error(ErrorKind::Usage, o.output + ": export writes glTF (.glb or .gltf)");
    if (!(o.dracoFraction > 0) || !std::isfinite(o.dracoFraction))
        throw Error(ErrorKind::Usage, "--draco-fraction must be a positive number");
    format::MrmFile file = readMrmFile(o.input);
    const double diagonal = diagonalOf(file.header);
    const std::vector<double> tolerances = lodTolerances(o.lods, file, diagonal);
    const bool uv = o.uv == "param";
    const UvAtlas atlas = uv ? baseComplexAtlas(file) : UvAtlas{};
    decode::DecodeOptions options;
    options.charts = uv;

    struct Level {
        double tolerance;
        std::uint32_t checkpoint;
        DecodedGltfLevel decoded;
    };
    std::vector<Level> levels;
    std::set<std::uint32_t> used;
    for (double tolerance : tolerances) {
        decode::LodRequest request;
        request.mode = decode::LodMode::Tolerance;
        request.tolerance = tolerance;
        decode::LodDecoder decoder;
        if (format::Status s = decoder.prepare(file, request, options); !s.ok()) {
            if (s.code == format::StatusCode::BadRequest || s.code == format::StatusCode::LimitExceeded)
                throwMeshError(o.input + ": " + s.message);
            throwParseError(o.input, describeStatus(s));
        }
        // Two tolerances met by the same checkpoint would give two identical levels.
        if (!used.insert(decoder.checkpoint()).second) {
            if (!ctx.quiet)
                std::fprintf(stderr, "tolerance %.6g: checkpoint %u already exported, level skipped\n",
                             tolerance, decoder.checkpoint());
            continue;
        }
        levels.push_back({tolerance, decoder.checkpoint(),
                          gltfLevelFromDecoder(decoder, o.draco, o.dracoFraction, uv ? &atlas : nullptr)});
    }
    // Finest first: MSFT_lod's node mesh is the highest detail, its ids go finer to coarser.
    std::sort(levels.begin(), levels.end(),
              [](const Level& a, const Level& b) { return a.checkpoint > b.checkpoint; });

    GltfDocument document;
    document.nodeName = gltfNodeName(file, o.input);
    document.binary = outFormat == MeshFileFormat::Glb;
    std::vector<double> bounds;
    for (const Level& l : levels) bounds.push_back(l.decoded.gltf.errorBound);
    document.screenCoverage = lodScreenCoverage(bounds, diagonal);
    for (const Level& l : levels) document.levels.push_back(l.decoded.gltf);
    writeFileBytes(o.output, encodeGltf(document));

    for (std::size_t i = 0; i < levels.size(); ++i) {
        const Level& l = levels[i];
        if (o.draco && !l.decoded.draco.met)
            std::fprintf(stderr,
                         "mrmesh: warning: LOD %zu: 30 Draco bits add %.6g, more than %.4g of its bound\n", i,
                         l.decoded.draco.error, o.dracoFraction);
        if (ctx.quiet) continue;
        std::fprintf(
            stderr,
            "LOD %zu: checkpoint %u, %zu faces, %zu vertices; error bound %.6g (%.4g%% of diagonal); "
            "screen coverage from %.4g",
            i, l.checkpoint, l.decoded.gltf.indices.size() / 3, l.decoded.gltf.positions.size() / 3,
            l.decoded.gltf.errorBound, 100.0 * l.decoded.gltf.errorBound / diagonal,
            document.screenCoverage[i]);
        if (o.draco)
            std::fprintf(stderr, "; Draco %d bits adds %.6g", l.decoded.draco.bits, l.decoded.draco.error);
        std::fprintf(stderr, "\n");
    }
    if (uv && !ctx.quiet)
        std::fprintf(
            stderr, "UV atlas: %zu charts (one per base face, shared by every level), %.0f%% of the square\n",
            atlas.corners.size(), 100 * atlas.coverage);
    if (!ctx.quiet) std::fprintf(stderr, "wrote %s: %zu levels\n", o.output.c_str(), levels.size());
    return 0;
}

} // namespace

void addExportCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<ExportOptions>();
    CLI::App* cmd = app.add_subcommand(
        "export",
        "Export a chain of levels of detail as one glTF (MSFT_lod) for engines that switch LODs.\n"
        "Node 0 (named after the input) holds the finest level; its MSFT_lod ids list the coarser levels' "
        "nodes, finer to coarser. Every node and mesh has extras \"mrmesh\": {\"error_bound\", \"faces\"}.\n"
        "Screen coverage (node extras \"MSFT_screencoverage\", one value per level, the smallest coverage "
        "at which the level is shown): a model of diagonal D at the fraction h of a 1080-pixel screen's "
        "height has D/(1080 h) per pixel, so a level of bound e stays under a pixel up to the coverage "
        "a(e) = min(1, (D/(1080 e))^2). Level i is shown from a(e of level i+1) up; the coarsest from 0.");
    cmd->add_option("input", o->input, "Input .mrm file")->required();
    cmd->add_option("output", o->output, "Output .glb or .gltf (buffer embedded)")->required();
    cmd->add_option("--lods", o->lods,
                    "Tolerances, comma-separated, absolute or % of the diagonal (2%,0.5%,0.1%); or a count N "
                    "of tolerances spaced geometrically between the coarsest and finest checkpoint bounds")
        ->required();
    cmd->add_flag("--draco", o->draco,
                  "KHR_draco_mesh_compression; each level's position bits keep quantization within "
                  "--draco-fraction of its bound (added to the bound written)");
    cmd->add_option("--draco-fraction", o->dracoFraction,
                    "Largest quantization error as a fraction of a level's error bound (default 0.1)");
    addUvOption(*cmd, o->uv);
    cmd->callback([o, &ctx] { ctx.exitCode = runExport(*o, ctx); });
}

} // namespace mrmesh::cli
