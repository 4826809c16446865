// glTF 2.0 export: .glb, or .gltf with its buffer embedded as a base64 data: URI (one
// self-contained file that validators, viewers and three.js load as is, with no companion
// .bin to lose; .glb is the compact form). One scene, one node named after the input, one
// mesh per level of detail; asset.generator "mrmesh".
//
// Each level is one TRIANGLES primitive with POSITION (float, with the min/max the spec
// requires), NORMAL (float, unit), TEXCOORD_0 (float) when the level has UVs, and indices (UNSIGNED_SHORT
// when every index fits below the primitive-restart value 65535, else UNSIGNED_INT). With Draco, the
// primitive carries KHR_draco_mesh_compression (in extensionsUsed and extensionsRequired) and no uncompressed
// fallback: its accessors have no bufferView, as the extension allows.
//
// Several levels form an MSFT_lod chain: node 0 (in the scene) holds the finest mesh, as
// MSFT_lod wants the node's own mesh to be the highest detail, and its extension lists the
// coarser levels' nodes, finer to coarser; those nodes are not in the scene. Node 0's extras
// carry "MSFT_screencoverage" (one value per level, see lodScreenCoverage).
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh {

struct GltfLevel {
    std::vector<float> positions;       // 3 per vertex
    std::vector<float> normals;         // 3 per vertex, unit; empty: computed by encodeGltf
    std::vector<std::uint32_t> indices; // 3 per triangle
    std::vector<float> texcoords;       // 2 per vertex (TEXCOORD_0), or empty
    int dracoBits = 0;                  // > 0: KHR_draco_mesh_compression, position bits
    // Written to the node's and mesh's extras as "mrmesh": {"error_bound", "faces", and with
    // Draco "draco_bits", "draco_error"} when errorBound >= 0.
    double errorBound = -1; // total: the stored bound plus the Draco error
    double dracoError = 0;  // dracoPositionError of this level
};

struct GltfDocument {
    std::string nodeName;
    std::vector<GltfLevel> levels;      // finest first; at least one
    std::vector<double> screenCoverage; // one per level when there are several
    bool binary = false;                // .glb
};

// The file's bytes. Throws Error(Mesh) for a level without triangles (glTF accessors cannot
// be empty) or one Draco refuses.
std::vector<std::uint8_t> encodeGltf(const GltfDocument& document);

// A level from a mesh of the mesh model: float positions, area-weighted unit normals.
GltfLevel gltfLevelFromMesh(const TriangleMesh& mesh);

// Area-weighted vertex normals, unit length; a vertex whose faces have no area gets +z, since
// glTF requires every NORMAL to be unit and it only affects shading of zero-area geometry.
std::vector<float> vertexNormals(const std::vector<float>& positions,
                                 const std::vector<std::uint32_t>& indices);

// The MSFT_screencoverage rule. A model whose bounding-box diagonal D spans the fraction h
// of the height of a 1080-pixel screen has about D / (1080·h) per pixel, so a level of bound
// ε stays under one pixel while h <= D / (1080·ε); its largest acceptable screen coverage
// (area fraction, the model's footprint taken as h² of the screen) is
//     a(ε) = min(1, (D / (1080·ε))²).
// MSFT_screencoverage[i] is the smallest coverage at which level i is shown (a renderer
// takes the first level, finest first, whose value the coverage reaches). Level i is needed
// exactly while the next coarser level is not acceptable, so value[i] = a(ε_{i+1}), and the
// coarsest level's value is 0 (shown however small, never culled). Bounds finest first; the
// values are non-increasing.
inline constexpr double kScreenPixels = 1080;
std::vector<double> lodScreenCoverage(const std::vector<double>& errorBounds, double diagonal);

} // namespace mrmesh
