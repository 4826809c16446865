// mrmesh decode IN.mrm OUT: any level of detail, by level, tolerance, triangle or byte budget.
#include "api/OptionText.h"
#include "cli/Command.h"
#include "cli/GltfLevel.h"
#include "cli/MrmInput.h"
#include "codec/decode/Decoder.h"
#include "convert/DracoEncode.h"
#include "convert/GltfWriter.h"
#include "convert/MeshIO.h"
#include "mesh/Error.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace mrmesh::cli {

namespace {

struct DecodeCommandOptions {
    std::string input, output;
    LodChoice lod;
    std::optional<std::uint64_t> bytes;
    bool uniform = false;
    bool draco = false;
    double dracoFraction = 0.1;
    std::string uv = "none";
};

int runDecode(const DecodeCommandOptions& o, const Context& ctx) {
    const MeshFileFormat outFormat = meshFormatFromPath(o.output);
    if (!canWriteMeshFormat(outFormat))
        throw Error(ErrorKind::Usage,
                    o.output + ": cannot write this format (write .obj .ply .off .drc .glb .gltf)");
    const bool gltf = outFormat == MeshFileFormat::Glb || outFormat == MeshFileFormat::Gltf;
    if (o.draco && !gltf && outFormat != MeshFileFormat::Drc)
        throw Error(ErrorKind::Usage, "--draco needs a .glb, .gltf or .drc output");
    if (!(o.dracoFraction > 0) || !std::isfinite(o.dracoFraction))
        throw Error(ErrorKind::Usage, "--draco-fraction must be a positive number");
    const bool uv = o.uv == "param";
    if (uv && !gltf) throw Error(ErrorKind::Usage, "--uv param needs a .glb or .gltf output");
    format::MrmFile file = readMrmFile(o.input, o.bytes.value_or(~0ull));
    const double diagonal = diagonalOf(file.header);
    const decode::LodRequest request = lodRequest(o.lod, diagonal);
    decode::DecodeOptions options;
    options.adaptive = !o.uniform;
    options.charts = uv;
    decode::LodDecoder decoder;
    prepareLod(decoder, file, request, options, o.input);
    std::size_t faceCount = decoder.triangleCount(), vertexCount = decoder.vertexCount();
    double bound = decoder.errorBound();
    DracoQuantization draco;
    if (gltf) {
        // glTF gets the decoder's float buffers and normals directly: no detour through the
        // double mesh model, whose normals would have to be recomputed.
        const UvAtlas atlas = uv ? baseComplexAtlas(file) : UvAtlas{};
        DecodedGltfLevel level =
            gltfLevelFromDecoder(decoder, o.draco, o.dracoFraction, uv ? &atlas : nullptr);
        vertexCount = level.gltf.positions.size() / 3;
        if (uv && !ctx.quiet)
            std::fprintf(stderr,
                         "UV atlas: %zu charts (one per base face), %.0f%% of the square, gutter %.3g\n",
                         atlas.corners.size(), 100 * atlas.coverage, atlas.gutter);
        GltfDocument document;
        document.nodeName = gltfNodeName(file, o.input);
        document.binary = outFormat == MeshFileFormat::Glb;
        draco = level.draco;
        bound = level.gltf.errorBound;
        document.levels.push_back(std::move(level.gltf));
        writeFileBytes(o.output, encodeGltf(document));
    } else {
        const TriangleMesh mesh = decodedMesh(decoder);
        if (o.draco) {
            std::vector<float> xyz(3 * mesh.positions.size());
            for (std::size_t v = 0; v < mesh.positions.size(); ++v)
                for (int k = 0; k < 3; ++k) xyz[3 * v + std::size_t(k)] = float(mesh.positions[v][k]);
            draco = chooseDracoBits(positionRange(xyz), o.dracoFraction * decoder.errorBound());
            bound += draco.error;
            writeFileBytes(o.output, encodeDrc(mesh, draco.bits));
        } else {
            writeMeshFile(o.output, mesh, gltfNodeName(file, o.input));
        }
    }
    if (o.draco && !draco.met)
        std::fprintf(stderr,
                     "mrmesh: warning: 30 Draco bits add %.6g, more than %.4g of the error bound %.6g\n",
                     draco.error, o.dracoFraction, decoder.errorBound());
    if (!ctx.quiet) {
        std::fprintf(
            stderr,
            "%s: checkpoint %u of %u, %zu faces, %zu vertices; error bound %.6g (%.4g%% of diagonal)\n",
            o.output.c_str(), decoder.checkpoint(), file.header.segmentCount, faceCount, vertexCount, bound,
            100.0 * bound / diagonal);
        if (o.draco)
            std::fprintf(stderr, "Draco: %d position bits, quantization adds %.6g (stored bound %.6g)\n",
                         draco.bits, draco.error, decoder.errorBound());
    }
    return 0;
}

} // namespace

void addDecodeCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<DecodeCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "decode",
        "Decode a level of detail from an .mrm file (the whole file by default) and print its error bound.\n"
        "The output is adaptive (exactly the decoded surface, refined only where needed) unless --uniform.\n"
        "glTF output: one node named after the input, with normals; --draco for Draco compression.");
    cmd->add_option("input", o->input, "Input .mrm file")->required();
    cmd->add_option("output", o->output, "Output mesh (.obj .ply .off .drc .glb .gltf; glTF with normals)")
        ->required();
    const auto [level, tolerance, faces] = addLodOptions(*cmd, o->lod);
    CLI::Option* bytes =
        cmd->add_option("--bytes", o->bytes, "Decode only the first N bytes (a partial stream)");
    level->excludes(bytes);
    tolerance->excludes(bytes);
    faces->excludes(bytes);
    cmd->add_flag("--uniform", o->uniform,
                  "Write the uniform mesh of the deepest level instead of the adaptive one");
    cmd->add_flag(
        "--draco", o->draco,
        "Draco-compress (.glb/.gltf: KHR_draco_mesh_compression; .drc): position bits chosen so "
        "quantization adds at most --draco-fraction of the bound, which the printed bound includes");
    cmd->add_option("--draco-fraction", o->dracoFraction,
                    "Largest quantization error as a fraction of the level's error bound (default 0.1)");
    addUvOption(*cmd, o->uv);
    cmd->callback([o, &ctx] { ctx.exitCode = runDecode(*o, ctx); });
}

} // namespace mrmesh::cli
