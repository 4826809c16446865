// mrmesh decode IN.mrm OUT: any level of detail, by level, tolerance, triangle or byte budget.
#include "cli/Command.h"
#include "cli/MrmInput.h"
#include "cli/Tolerance.h"
#include "codec/decode/Decoder.h"
#include "convert/MeshIO.h"
#include "mesh/Error.h"

#include <cstdio>
#include <memory>
#include <optional>

namespace mrmesh::cli {

namespace {

struct DecodeCommandOptions {
    std::string input, output;
    std::optional<int> level;
    std::optional<std::string> tolerance;
    std::optional<std::uint64_t> faces, bytes;
    bool uniform = false;
};

int runDecode(const DecodeCommandOptions& o, const Context& ctx) {
    if (!canWriteMeshFormat(meshFormatFromPath(o.output)))
        throw Error(ErrorKind::Usage, o.output + ": cannot write this format (write .obj, .ply or .off)");
    format::MrmFile file = readMrmFile(o.input, o.bytes.value_or(~0ull));
    const double diagonal = diagonalOf(file.header);
    decode::LodRequest request;
    if (o.level) {
        request.mode = decode::LodMode::Level;
        request.level = *o.level;
    } else if (o.tolerance) {
        request.mode = decode::LodMode::Tolerance;
        request.tolerance = parseTolerance(*o.tolerance, "--tolerance").absolute(diagonal);
    } else if (o.faces) {
        request.mode = decode::LodMode::Faces;
        request.faces = *o.faces;
    }
    decode::DecodeOptions options;
    options.adaptive = !o.uniform;
    decode::LodDecoder decoder;
    if (format::Status s = decoder.prepare(file, request, options); !s.ok()) {
        if (s.code == format::StatusCode::BadRequest || s.code == format::StatusCode::LimitExceeded)
            throwMeshError(o.input + ": " + s.message);
        throwParseError(o.input, describeStatus(s));
    }
    TriangleMesh mesh;
    std::vector<double> positions(3 * decoder.vertexCount());
    decoder.writePositions(positions.data());
    mesh.positions.resize(decoder.vertexCount());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        mesh.positions[v] = {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]};
    mesh.triangles.resize(decoder.triangleCount());
    decoder.writeIndices(mesh.triangles.empty() ? nullptr : mesh.triangles.front().data());
    writeMeshFile(o.output, mesh);
    if (!ctx.quiet)
        std::fprintf(
            stderr,
            "%s: checkpoint %u of %u, %zu faces, %zu vertices; error bound %.6g (%.4g%% of diagonal)\n",
            o.output.c_str(), decoder.checkpoint(), file.header.segmentCount, mesh.triangles.size(),
            mesh.positions.size(), decoder.errorBound(), 100.0 * decoder.errorBound() / diagonal);
    return 0;
}

} // namespace

void addDecodeCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<DecodeCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "decode",
        "Decode a level of detail from an .mrm file (the whole file by default) and print its error bound.\n"
        "The output is adaptive (exactly the decoded surface, refined only where needed) unless --uniform.");
    cmd->add_option("input", o->input, "Input .mrm file")->required();
    cmd->add_option("output", o->output, "Output mesh (.obj .ply .off)")->required();
    CLI::Option* level =
        cmd->add_option("--level", o->level, "Uniform subdivision level j (0 = base complex)");
    CLI::Option* tolerance =
        cmd->add_option("--tolerance", o->tolerance,
                        "Smallest prefix whose bound meets this: absolute, or % of the diagonal");
    CLI::Option* faces =
        cmd->add_option("--faces", o->faces, "Largest checkpoint with at most this many faces");
    CLI::Option* bytes =
        cmd->add_option("--bytes", o->bytes, "Decode only the first N bytes (a partial stream)");
    level->excludes(tolerance, faces, bytes);
    tolerance->excludes(faces, bytes);
    faces->excludes(bytes);
    cmd->add_flag("--uniform", o->uniform,
                  "Write the uniform mesh of the deepest level instead of the adaptive one");
    cmd->callback([o, &ctx] { ctx.exitCode = runDecode(*o, ctx); });
}

} // namespace mrmesh::cli
