#include "convert/MeshIO.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace mrmesh {

MeshFileFormat meshFormatFromPath(std::string_view path) {
    std::size_t dot = path.find_last_of('.');
    std::size_t slash = path.find_last_of("/\\");
    if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash))
        return MeshFileFormat::Unknown;
    std::string ext(path.substr(dot + 1));
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == "obj") return MeshFileFormat::Obj;
    if (ext == "ply") return MeshFileFormat::Ply;
    if (ext == "off") return MeshFileFormat::Off;
    if (ext == "stl") return MeshFileFormat::Stl;
    if (ext == "gltf") return MeshFileFormat::Gltf;
    if (ext == "glb") return MeshFileFormat::Glb;
    if (ext == "drc") return MeshFileFormat::Drc;
    return MeshFileFormat::Unknown;
}

bool canReadMeshFormat(MeshFileFormat format) {
    return format != MeshFileFormat::Unknown;
}

bool canWriteMeshFormat(MeshFileFormat format) {
    return format == MeshFileFormat::Obj || format == MeshFileFormat::Ply || format == MeshFileFormat::Off ||
           format == MeshFileFormat::Drc || format == MeshFileFormat::Glb || format == MeshFileFormat::Gltf;
}

} // namespace mrmesh
