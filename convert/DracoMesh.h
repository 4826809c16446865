// Decoding of one Draco-compressed triangle mesh, shared by the .drc reader and the glTF
// reader's KHR_draco_mesh_compression primitives.
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <span>
#include <string>

namespace mrmesh {

// The positions of the mesh's points (Draco's de-duplicated vertices) and its faces, which
// index points. `positionUniqueId` selects the POSITION attribute by its Draco unique id,
// as KHR_draco_mesh_compression names it; a negative id takes the mesh's first POSITION
// attribute. Throws Error(Parse) naming `name` for a point cloud, a decoder failure, a
// missing or malformed position attribute or a face that indexes no point.
TriangleMesh decodeDracoMesh(std::span<const std::uint8_t> bytes, const std::string& name,
                             int positionUniqueId);

} // namespace mrmesh
