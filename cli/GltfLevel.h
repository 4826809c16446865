// A decoded level of detail as a glTF mesh, shared by `decode` (one level) and `export` (an
// MSFT_lod chain): float positions, the decoder's normals and, with Draco, the position bits
// chosen so that quantization adds at most `dracoFraction` of the level's bound, and with
// `--uv param` TEXCOORD_0 from the base-face atlas (convert/UvAtlas.h).
#pragma once

#include "codec/decode/Decoder.h"
#include "convert/DracoEncode.h"
#include "convert/GltfWriter.h"
#include "convert/UvAtlas.h"
#include "mesh/Error.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

namespace mrmesh::cli {

struct DecodedGltfLevel {
    GltfLevel gltf;          // gltf.errorBound: the stored bound plus the Draco error
    double storedBound = 0;  // the checkpoint's bound
    DracoQuantization draco; // bits 0 without Draco
};

// The atlas of the file's base complex, at its dequantized positions (spec §5).
inline UvAtlas baseComplexAtlas(const format::MrmFile& file) {
    std::vector<std::array<double, 3>> positions(file.base.positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v)
        for (int a = 0; a < 3; ++a)
            positions[v][a] =
                file.header.origin[a] + file.header.baseStep * double(file.base.positions[v][a]);
    return packBaseFaceAtlas(positions, file.base.faces);
}

// The decoder must have been prepared with DecodeOptions::charts when atlas is given.
inline DecodedGltfLevel gltfLevelFromDecoder(const decode::LodDecoder& decoder, bool draco,
                                             double dracoFraction, const UvAtlas* atlas = nullptr) {
    DecodedGltfLevel out;
    GltfLevel& level = out.gltf;
    level.positions.resize(3 * decoder.vertexCount());
    level.normals.resize(3 * decoder.vertexCount());
    level.indices.resize(3 * decoder.triangleCount());
    decoder.writePositions(level.positions.data());
    decoder.writeIndices(level.indices.data());
    // The decoder's normals, except that glTF needs unit ones where a vertex's faces have no
    // area (the decoder writes 0 there); vertexNormals() gives those +z.
    decoder.writeNormals(level.normals.data());
    for (std::size_t v = 0; v < decoder.vertexCount(); ++v) {
        float* n = &level.normals[3 * v];
        if (n[0] == 0 && n[1] == 0 && n[2] == 0) n[2] = 1;
    }
    if (atlas) {
        std::vector<std::uint32_t> baseFaces(decoder.triangleCount());
        std::vector<double> barycentric(6 * decoder.triangleCount());
        if (!decoder.writeCharts(baseFaces.data(), barycentric.data()))
            throwMeshError("--uv param: the decoder was prepared without chart coordinates");
        applyUvAtlas(level, baseFaces, barycentric, *atlas);
    }
    out.storedBound = decoder.errorBound();
    if (draco) {
        out.draco = chooseDracoBits(positionRange(level.positions), dracoFraction * out.storedBound);
        level.dracoBits = out.draco.bits;
        level.dracoError = out.draco.error;
    }
    level.errorBound = out.storedBound + level.dracoError;
    return out;
}

// --uv none|param, shared by decode and export.
inline void addUvOption(CLI::App& cmd, std::string& uv) {
    cmd.add_option("--uv", uv,
                   "param: TEXCOORD_0 from the parametrization, one chart per base face packed into [0,1]^2 "
                   "without overlap (4-texel gutters at 1024^2); vertices on chart seams are split. The same "
                   "atlas serves every level, so a texture baked once fits them all. none (default): no UVs")
        ->check(CLI::IsMember({"none", "param"}));
}

// The node name: the name stored in the file, else the .mrm file's stem.
inline std::string gltfNodeName(const format::MrmFile& file, const std::string& path) {
    return file.name.empty() ? std::filesystem::path(path).stem().string() : file.name;
}

} // namespace mrmesh::cli
