// mrmesh render IN OUT.png: a picture of any mesh the CLI reads, or of a level of detail of an
// .mrm file, drawn by the software renderer of render/ (z-buffer, flat or Phong shading). The
// coloured PLY stages of `remesh --debug-dir` keep their face colours and paths.
#include "cli/Command.h"
#include "cli/MrmInput.h"
#include "cli/PictureOptions.h"
#include "cli/ReadInput.h"
#include "convert/MeshIO.h"
#include "mesh/DescribeVertex.h"
#include "mesh/Error.h"
#include "render/Renderer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>

namespace mrmesh::cli {

namespace {

struct RenderCommandOptions {
    std::string input, output;
    std::string size = "800x600";
    PictureOptions picture;
    LodChoice lod;
    bool noEdges = false;
};

bool isMrmPath(const std::string& path) {
    std::size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return false;
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == "mrm";
}

int runRender(const RenderCommandOptions& o, const Context& ctx) {
    checkPngOutput(o.output);
    render::RenderOptions options = renderOptionsFrom(o.picture);
    const auto [width, height] = render::parseImageSize(o.size);
    options.width = width;
    options.height = height;
    const bool mrm = isMrmPath(o.input);
    if (!mrm && (o.lod.level || o.lod.tolerance || o.lod.faces))
        throw Error(ErrorKind::Usage, "--level, --tolerance and --faces need an .mrm input");
    if (!mrm && !canReadMeshFormat(meshFormatFromPath(o.input)))
        throw Error(ErrorKind::Usage,
                    o.input + ": cannot read this format (read .obj .ply .off .stl .gltf .glb .drc .mrm)");

    ImportedMesh in;
    std::string what;
    if (mrm) {
        const format::MrmFile file = readMrmFile(o.input);
        decode::LodDecoder decoder;
        prepareLod(decoder, file, lodRequest(o.lod, diagonalOf(file.header)), {}, o.input);
        in.mesh = decodedMesh(decoder);
        char text[160];
        std::snprintf(text, sizeof text, "checkpoint %u of %u, error bound %.4g%% of diagonal",
                      decoder.checkpoint(), file.header.segmentCount,
                      100.0 * decoder.errorBound() / diagonalOf(file.header));
        what = text;
    } else {
        in = readInputMesh(o.input, ctx.quiet);
    }
    if (in.mesh.triangles.empty()) throwMeshError(o.input + ": nothing to render (no triangles)");
    // As every other command refuses them: a picture that silently leaves out the faces of a NaN
    // vertex would look like a correct one.
    for (const Triangle& t : in.mesh.triangles)
        for (VertexId v : t) {
            const Vec3& p = in.mesh.positions[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                throwMeshError(o.input + ": " + describeVertex(v, p) + " has a non-finite coordinate");
        }
    render::Scene scene;
    scene.mesh = &in.mesh;
    scene.faceColors = in.faceColors;
    if (!o.noEdges) {
        scene.edges = in.edges;
        scene.edgeColors = in.edgeColors;
    }
    const render::Image image = render::renderScene(scene, options);
    writePng(o.output, image);
    if (!ctx.quiet)
        std::fprintf(stderr, "%s: %dx%d, %zu faces%s%s%s\n", o.output.c_str(), width, height,
                     in.mesh.triangles.size(), in.faceColors.empty() ? "" : ", face colours",
                     what.empty() ? "" : "; ", what.c_str());
    return 0;
}

} // namespace

void addRenderCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<RenderCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Render a mesh to a PNG picture with a software rasteriser (z-buffer, flat or Phong shading).\n"
        "IN: .obj .ply .off .stl .gltf .glb .drc, or .mrm (the whole file unless --level, --tolerance or\n"
        "--faces). Coloured PLY files (remesh --debug-dir) keep their face colours and edges.");
    cmd->add_option("input", o->input, "Input mesh or .mrm file")->required();
    cmd->add_option("output", o->output, "Output .png file")->required();
    cmd->add_option("--size", o->size, "Picture size WIDTHxHEIGHT in pixels (at most 16384 per side)")
        ->default_str("800x600");
    addPictureOptions(*cmd, o->picture);
    cmd->add_flag("--no-edges", o->noEdges, "Do not draw the edge segments a coloured PLY file carries");
    addLodOptions(*cmd, o->lod);
    cmd->callback([o, &ctx] { ctx.exitCode = runRender(*o, ctx); });
}

} // namespace mrmesh::cli
