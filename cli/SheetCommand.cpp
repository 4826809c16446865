// mrmesh sheet IN OUT.png: the paper's Colour Plate 1 for any mesh, in one picture. It encodes
// the mesh in memory (Eck et al. §3-7 and App. A), renders the base-complex stages the encoder
// went through and three levels of detail decoded from the in-memory .mrm, all with the same
// camera, and lays them out 3×3 with captions:
//   (a) input  (b) Voronoi-like tiles  (c) initial paths
//   (d) straightened paths  (e) base mesh  (f) remesh M^J
//   (g) (h) (i) levels of detail, coarse to fine, with their stored error bounds
#include "api/OptionText.h"
#include "cli/Command.h"
#include "cli/DebugStages.h"
#include "cli/EncoderInput.h"
#include "cli/MrmInput.h"
#include "cli/PictureOptions.h"
#include "cli/Progress.h"
#include "codec/decode/Decoder.h"
#include "codec/encode/EncodeMesh.h"
#include "format/MrmReader.h"
#include "mesh/Error.h"
#include "render/Renderer.h"
#include "render/Text.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

namespace mrmesh::cli {

namespace {

struct SheetCommandOptions {
    std::string input, output;
    std::string eps1 = "0.5%", eps2 = "0.7%";
    std::string lods;
    std::string size = "480x400";
    PictureOptions picture;
};

struct Panel {
    std::string title, detail;
    render::Image image;
};

std::string withThousands(std::uint64_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out.push_back(',');
        out.push_back(digits[i]);
    }
    return out;
}

std::string formatted(const char* fmt, double a, double b = 0) {
    char text[128];
    std::snprintf(text, sizeof text, fmt, a, b);
    return text;
}

std::vector<std::string> splitCommas(const std::string& s) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        std::size_t comma = s.find(',', start);
        parts.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) return parts;
        start = comma + 1;
    }
}

// Three checkpoints for the level-of-detail panels: the first with coefficients (checkpoint 0
// is K⁰ alone, panel (e)), the last, and between them the one whose face count is nearest the
// geometric mean of theirs, so that the three differ visibly however the checkpoints fall.
std::array<std::uint32_t, 3> spreadCheckpoints(const format::Vector<format::Checkpoint>& checkpoints) {
    const std::uint32_t last = std::uint32_t(checkpoints.size() - 1),
                        first = std::min<std::uint32_t>(1, last);
    auto logFaces = [&](std::uint32_t c) {
        return std::log(double(std::max<std::uint64_t>(1, checkpoints[c].faces)));
    };
    const double target = 0.5 * (logFaces(first) + logFaces(last));
    std::uint32_t middle = first;
    double best = std::numeric_limits<double>::infinity();
    for (std::uint32_t c = first; c <= last; ++c) {
        const bool inner = c != first && c != last;
        const double d = std::abs(logFaces(c) - target) + (inner ? 0 : 1e6);
        if (d < best) best = d, middle = c;
    }
    return {first, middle, last};
}

// The captioned panels in a 3-column grid, each caption in a band above its picture.
render::Image layOut(const std::vector<Panel>& panels, int panelWidth, int panelHeight, int bandHeight) {
    const int columns = 3, rows = int((panels.size() + 2) / 3);
    const render::Color frame{200, 204, 210}, ink{25, 25, 30}, grey{85, 88, 95};
    render::Image sheet(columns * panelWidth, rows * panelHeight, {255, 255, 255});
    const double titleSize = bandHeight * 0.42, detailSize = bandHeight * 0.33;
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const int x0 = int(i % 3) * panelWidth, y0 = int(i / 3) * panelHeight;
        sheet.paste(panels[i].image, x0, y0 + bandHeight);
        const int margin = std::max(2, bandHeight / 8);
        render::drawText(sheet, x0 + margin, y0 + margin, panels[i].title, titleSize, ink);
        render::drawText(sheet, x0 + margin, y0 + margin + int(titleSize * 1.15), panels[i].detail,
                         detailSize, grey);
        sheet.fillRect(x0, y0, panelWidth, 1, frame);
        sheet.fillRect(x0, y0, 1, panelHeight, frame);
    }
    sheet.fillRect(0, sheet.height - 1, sheet.width, 1, frame);
    sheet.fillRect(sheet.width - 1, 0, 1, sheet.height, frame);
    return sheet;
}

int runSheet(const SheetCommandOptions& o, const Context& ctx) {
    const auto start = std::chrono::steady_clock::now();
    checkPngOutput(o.output);
    render::RenderOptions options = renderOptionsFrom(o.picture);
    const auto [panelWidth, panelHeight] = render::parseImageSize(o.size);
    render::checkImageSize(3 * panelWidth, 3 * panelHeight, "--size (3x3 panels)");
    const int bandHeight = std::clamp(panelHeight / 8, 12, 200);
    if (panelHeight < 2 * bandHeight || panelWidth < 16)
        throw Error(ErrorKind::Usage, "--size: panels must be at least 16 pixels wide and 24 high");
    options.width = panelWidth;
    options.height = panelHeight - bandHeight;
    Tolerance eps1 = parseTolerance(o.eps1, "--eps1"), eps2 = parseTolerance(o.eps2, "--eps2");
    std::vector<Tolerance> lods;
    if (!o.lods.empty()) {
        for (const std::string& part : splitCommas(o.lods)) lods.push_back(parseTolerance(part, "--lods"));
        if (lods.size() != 3) throw Error(ErrorKind::Usage, "--lods takes three tolerances, e.g. 2%,1%,0.5%");
    }

    Progress progress(ctx.quiet);
    EncoderInput input = readEncoderInput(o.input, progress, ctx.quiet);
    const TriangleMesh& mesh = input.mesh;
    const double diagonal = input.diagonal;
    EncodeOptions encode;
    encode.remesh.epsilon1 = eps1.absolute(diagonal);
    encode.compression.epsilon2 = eps2.absolute(diagonal);
    if (!(encode.remesh.epsilon1 > 0)) throw Error(ErrorKind::Usage, "--eps1 must be positive");
    if (!(encode.compression.epsilon2 > 0)) throw Error(ErrorKind::Usage, "--eps2 must be positive");
    encode.name = std::filesystem::path(o.input).filename().string();
    const EncodeResult r = encodeMesh(mesh, encode, [&](const std::string& name) { progress.stage(name); });

    progress.stage("decoding levels of detail");
    format::MrmFile file;
    if (format::Status s = format::readMrm(r.bytes.data(), r.bytes.size(), file); !s.ok())
        throwMeshError("the encoded stream does not read back: " + describeStatus(s));
    std::vector<decode::LodRequest> requests(3);
    const std::array<std::uint32_t, 3> spread = spreadCheckpoints(file.checkpoints);
    for (std::size_t k = 0; k < 3; ++k) {
        if (lods.empty()) {
            requests[k].mode = decode::LodMode::Checkpoint;
            requests[k].checkpoint = spread[k];
        } else {
            requests[k].mode = decode::LodMode::Tolerance;
            requests[k].tolerance = lods[k].absolute(diagonal);
        }
    }
    std::vector<TriangleMesh> lodMeshes;
    std::vector<Panel> panels;
    const char* letters = "ghi";
    std::vector<std::pair<std::string, std::string>> lodCaptions;
    for (int k = 0; k < 3; ++k) {
        decode::LodDecoder decoder;
        prepareLod(decoder, file, requests[std::size_t(k)], {}, "level of detail " + std::to_string(k + 1));
        lodMeshes.push_back(decodedMesh(decoder));
        lodCaptions.push_back({std::string("(") + letters[k] + ") level of detail " + std::to_string(k + 1),
                               withThousands(decoder.triangleCount()) + " faces, bound " +
                                   formatted("%.2f%%", 100.0 * decoder.errorBound() / diagonal) +
                                   " of diagonal"});
    }

    progress.stage("rendering");
    options.fit = render::boundingSphere(mesh); // one camera for every panel
    auto draw = [&](const TriangleMesh& m, const std::vector<Rgb>& colors,
                    const std::vector<std::array<VertexId, 2>>& edges, const std::vector<Rgb>& edgeColors) {
        render::Scene scene;
        scene.mesh = &m;
        scene.faceColors = colors;
        scene.edges = edges;
        scene.edgeColors = edgeColors;
        return render::renderScene(scene, options);
    };
    const std::string eps = render::haveTrueTypeFont() ? "\u03b5\u2081" : "eps1";
    panels.push_back({"(a) input", withThousands(mesh.triangles.size()) + " faces", draw(mesh, {}, {}, {})});
    const std::vector<DebugStage> stages = debugStages(r.remesh);
    const BaseComplexStats& bs = r.remesh.base.stats;
    const std::string details[5] = {
        withThousands(bs.tiles) + " tiles",
        withThousands(r.remesh.base.initialPaths.size()) + " paths (Delaunay-like triangulation)",
        withThousands(bs.straightened) + " paths straightened (harmonic maps)",
        withThousands(r.remesh.base.baseMesh.triangles.size()) + " faces",
        "J = " + std::to_string(r.remesh.remesh.level()) + ", " +
            withThousands(r.remesh.remesh.mesh.triangles.size()) + " faces, " + eps + " = " +
            formatted("%.2f%%", 100.0 * file.header.epsilon1 / diagonal)};
    const char* stageLetters = "bcdef";
    for (std::size_t s = 0; s < stages.size() && s < 5; ++s) {
        const ColoredMesh& c = stages[s].mesh;
        // The base mesh is a coarse polyhedron: smooth shading would hide its faces.
        const render::ShadingMode shading = options.shading;
        if (s == 3) options.shading = render::ShadingMode::Flat;
        panels.push_back({std::string("(") + stageLetters[s] + ") " + stages[s].title, details[s],
                          draw(c.mesh, c.faceColors, c.edges, c.edgeColors)});
        options.shading = shading;
    }
    for (int k = 0; k < 3; ++k)
        panels.push_back({lodCaptions[std::size_t(k)].first, lodCaptions[std::size_t(k)].second,
                          draw(lodMeshes[std::size_t(k)], {}, {}, {})});

    progress.stage("writing " + o.output);
    const render::Image sheet = layOut(panels, panelWidth, panelHeight, bandHeight);
    writePng(o.output, sheet);
    progress.done();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!ctx.quiet)
        std::fprintf(stderr,
                     "%s: %dx%d, 9 panels of %dx%d; %u base faces, level %d, %zu bytes of .mrm; %.2f s\n",
                     o.output.c_str(), sheet.width, sheet.height, panelWidth, panelHeight,
                     file.header.baseFaceCount, file.header.levels, r.bytes.size(), seconds);
    return 0;
}

} // namespace

void addSheetCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<SheetCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "sheet",
        "A contact sheet like Colour Plate 1 of Eck et al.: encode IN in memory and render, with one "
        "camera,\n"
        "(a) the input, (b) the Voronoi-like tiles, (c) the initial paths, (d) the straightened paths,\n"
        "(e) the base mesh, (f) the remesh, (g)-(i) three levels of detail decoded from the .mrm stream.");
    cmd->add_option("input", o->input, kEncoderInputHelp)->required();
    cmd->add_option("output", o->output, "Output .png file")->required();
    cmd->add_option("--eps1", o->eps1, "Remeshing tolerance: absolute, or % of the bounding-box diagonal")
        ->default_str("0.5%");
    cmd->add_option("--eps2", o->eps2, "Compression tolerance: absolute, or % of the diagonal")
        ->default_str("0.7%");
    cmd->add_option(
        "--lods", o->lods,
        "Three tolerances a,b,c for panels (g)-(i) (absolute or %); default: the first checkpoint "
        "with coefficients, the last, and the one whose face count is nearest the geometric "
        "mean of theirs");
    cmd->add_option("--size", o->size,
                    "Size of one panel WIDTHxHEIGHT (caption included); the sheet is 3x3 panels")
        ->default_str("480x400");
    addPictureOptions(*cmd, o->picture);
    cmd->callback([o, &ctx] { ctx.exitCode = runSheet(*o, ctx); });
}

} // namespace mrmesh::cli
