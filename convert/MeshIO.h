// Reading and writing plain meshes, chosen by file extension (case-insensitive).
//   read:  .obj .ply .off .stl .gltf .glb .drc
//   write: .obj .ply (binary little-endian) .off .drc (exact float positions) .glb .gltf
//          (convert/GltfWriter.h: one node, normals computed, buffer embedded in .gltf)
// Errors: Error(Io) when the file cannot be read or written, Error(Parse) with the file
// name and a line or byte offset when it is malformed, truncated or hostile, Error(Mesh)
// when a well-formed file cannot hold a triangle at all (a PLY with neither a face nor a
// tristrips element). Input quoted in a message or warning is escaped (mesh/MessageText.h).
#pragma once

#include "convert/ImportedMesh.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mrmesh {

enum class MeshFileFormat { Unknown, Obj, Ply, Off, Stl, Gltf, Glb, Drc };

MeshFileFormat meshFormatFromPath(std::string_view path);
bool canReadMeshFormat(MeshFileFormat format);
bool canWriteMeshFormat(MeshFileFormat format);

// The largest file any reader accepts; larger ones are refused before they are read.
inline constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t(4) << 30;

ImportedMesh readMeshFile(const std::string& path);
// `name` names the glTF node and mesh; empty: the output file's stem.
void writeMeshFile(const std::string& path, const TriangleMesh& mesh, const std::string& name = {});
// Writes bytes to a file; Error(Io) naming the file on failure.
void writeFileBytes(const std::string& path, const std::vector<std::uint8_t>& bytes);
// The whole file, up to kMaxMeshFileBytes; Error(Io) otherwise.
std::vector<std::uint8_t> readFileBytes(const std::string& path);

// In-memory readers, the entry points of the fuzz targets and the robustness tests. `name`
// is used in error messages only. `baseDir` is where a .gltf looks for external buffers.
ImportedMesh readObj(std::span<const std::uint8_t> bytes, const std::string& name);
ImportedMesh readPly(std::span<const std::uint8_t> bytes, const std::string& name);
ImportedMesh readOff(std::span<const std::uint8_t> bytes, const std::string& name);
ImportedMesh readStl(std::span<const std::uint8_t> bytes, const std::string& name);
ImportedMesh readGltf(std::span<const std::uint8_t> bytes, const std::string& name,
                      const std::string& baseDir);
ImportedMesh readGlb(std::span<const std::uint8_t> bytes, const std::string& name,
                     const std::string& baseDir);
ImportedMesh readDrc(std::span<const std::uint8_t> bytes, const std::string& name);

} // namespace mrmesh
