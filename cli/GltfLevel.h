// A decoded level of detail as a glTF mesh, shared by `decode` (one level) and `export` (an
// MSFT_lod chain): float positions, the decoder's normals and, with Draco, the position bits
// chosen so that quantization adds at most `dracoFraction` of the level's bound.
#pragma once

#include "codec/decode/Decoder.h"
#include "convert/DracoEncode.h"
#include "convert/GltfWriter.h"

#include <filesystem>
#include <string>

namespace mrmesh::cli {

struct DecodedGltfLevel {
    GltfLevel gltf;          // gltf.errorBound: the stored bound plus the Draco error
    double storedBound = 0;  // the checkpoint's bound
    DracoQuantization draco; // bits 0 without Draco
};

inline DecodedGltfLevel gltfLevelFromDecoder(const decode::LodDecoder& decoder, bool draco,
                                             double dracoFraction) {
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
    out.storedBound = decoder.errorBound();
    if (draco) {
        out.draco = chooseDracoBits(positionRange(level.positions), dracoFraction * out.storedBound);
        level.dracoBits = out.draco.bits;
        level.dracoError = out.draco.error;
    }
    level.errorBound = out.storedBound + level.dracoError;
    return out;
}

// The node name: the name stored in the file, else the .mrm file's stem.
inline std::string gltfNodeName(const format::MrmFile& file, const std::string& path) {
    return file.name.empty() ? std::filesystem::path(path).stem().string() : file.name;
}

} // namespace mrmesh::cli
