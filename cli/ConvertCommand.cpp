// mrmesh convert IN OUT: between the mesh formats, chosen by extension.
#include "cli/Command.h"
#include "cli/Progress.h"
#include "cli/ReadInput.h"
#include "convert/MeshIO.h"
#include "mesh/Clean.h"
#include "mesh/Error.h"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace mrmesh::cli {

namespace {

struct ConvertOptions {
    std::string input, output;
    bool clean = false;
};

int runConvert(const ConvertOptions& o, const Context& ctx) {
    if (!canWriteMeshFormat(meshFormatFromPath(o.output)))
        throw Error(ErrorKind::Usage,
                    o.output + ": cannot write this format (write .obj .ply .off .drc .glb .gltf)");
    Progress progress(ctx.quiet);
    progress.stage("reading " + o.input);
    ImportedMesh imported = readInputMesh(o.input, ctx.quiet, &progress);
    TriangleMesh mesh = std::move(imported.mesh);
    if (o.clean) {
        progress.stage("cleaning");
        CleanReport report;
        mesh = cleanMesh(mesh, CleanOptions{}, report);
        if (!report.refusal.empty()) std::fprintf(stderr, "mrmesh: warning: %s\n", report.refusal.c_str());
    }
    progress.stage("writing " + o.output);
    // A glTF node is named after the input (what the user converted), not the output file.
    writeMeshFile(o.output, mesh, std::filesystem::path(o.input).stem().string());
    progress.done();
    if (!ctx.quiet)
        std::fprintf(stderr, "wrote %s: %zu vertices, %zu triangles\n", o.output.c_str(),
                     mesh.positions.size(), mesh.triangles.size());
    return 0;
}

} // namespace

void addConvertCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<ConvertOptions>();
    CLI::App* cmd = app.add_subcommand(
        "convert", "Convert a mesh between formats (by extension).\n"
                   "Reads .obj .ply .off .stl .gltf .glb .drc; writes .obj .ply .off .drc .glb .gltf.\n"
                   "glTF: every triangle primitive of the default scene, node "
                   "transforms applied, merged into one mesh (materials dropped).\n"
                   "Writes .drc with exact float positions, glTF with one node "
                   "named after the input and computed normals.");
    cmd->add_option("input", o->input, "Input mesh file")->required();
    cmd->add_option("output", o->output, "Output mesh file")->required();
    cmd->add_flag("--clean", o->clean, "Run the cleaning pass (weld, drop degenerate faces, repair) first");
    cmd->callback([o, &ctx] { ctx.exitCode = runConvert(*o, ctx); });
}

} // namespace mrmesh::cli
