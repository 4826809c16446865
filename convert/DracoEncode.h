// Draco encoding of one triangle mesh, shared by the .drc writer and the glTF writer's
// KHR_draco_mesh_compression primitives (draco::Encoder directly; tinygltf's Draco support
// is not compiled, see TinyGltfImplementation.cpp).
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace mrmesh {

// Draco quantizes positions on a cubic grid: the side is the largest extent `range` of the
// points' bounding box and has 2^bits − 1 steps. A point moves by at most half a step per
// axis, so by at most √3·range / (2·(2^bits − 1)) — the error this returns (float rounding of
// the dequantized value aside, which any float output has as well).
double dracoPositionError(double range, int bits);

struct DracoQuantization {
    int bits = 0;     // position quantization bits, 1..30 (0: positions stored as raw floats)
    double error = 0; // dracoPositionError(range, bits): how far a position may move
    bool met = true;  // false when even 30 bits exceed the requested error
};

// The fewest position bits whose error is at most maxError (30 when none is, met = false).
DracoQuantization chooseDracoBits(double range, double maxError);

// The largest side of the bounding box of xyz triples.
double positionRange(std::span<const float> xyz);

inline constexpr int kDracoNormalBits = 10; // normals only shade: 10 bits (octahedral) suffice
// UVs span [0, 1]: 12 bits move one by at most 1/8190, an eighth of a texel of a 1024² atlas.
inline constexpr int kDracoTexcoordBits = 12;

struct DracoEncoded {
    std::vector<std::uint8_t> bytes;
    int positionId = -1; // Draco unique ids, as KHR_draco_mesh_compression names them
    int normalId = -1;   // -1 without normals
    int texcoordId = -1; // -1 without texture coordinates
};

// positions and normals (3 floats per vertex, normals empty or unit), texcoords (2 per
// vertex or empty), indices 3 per triangle. positionBits 0 stores positions unquantized (exact floats).
// Edgebreaker connectivity, so the decoded points and faces come in Draco's order, not the input's. Throws
// Error(Mesh) if Draco refuses the mesh.
DracoEncoded encodeDraco(std::span<const float> positions, std::span<const float> normals,
                         std::span<const std::uint32_t> indices, int positionBits,
                         std::span<const float> texcoords = {});

// A .drc file: positions only; positionBits 0 keeps the float positions exact (what
// `convert` promises: the mesh as read, to float rounding).
std::vector<std::uint8_t> encodeDrc(const TriangleMesh& mesh, int positionBits = 0);

} // namespace mrmesh
