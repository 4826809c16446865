// TEMPORARY: readGltf, readGlb and readDrc are implemented on another branch
// (convert/GltfReader.cpp, convert/DrcReader.cpp). These stubs keep this branch linking;
// delete this file when merging.
#include "convert/MeshIO.h"
#include "mesh/Error.h"

namespace mrmesh {

ImportedMesh readGltf(std::span<const std::uint8_t>, const std::string& name, const std::string&) {
    throw Error(ErrorKind::Parse, name + ": glTF reading is not built on this branch");
}

ImportedMesh readGlb(std::span<const std::uint8_t>, const std::string& name, const std::string&) {
    throw Error(ErrorKind::Parse, name + ": GLB reading is not built on this branch");
}

ImportedMesh readDrc(std::span<const std::uint8_t>, const std::string& name) {
    throw Error(ErrorKind::Parse, name + ": Draco reading is not built on this branch");
}

} // namespace mrmesh
