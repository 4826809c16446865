#include "convert/DracoMesh.h"
#include "convert/MeshIO.h"
#include "mesh/Error.h"

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/mesh/mesh.h>

#include <memory>
#include <new>
#include <stdexcept>

namespace mrmesh {

namespace {

std::unique_ptr<draco::Mesh> decodeMesh(draco::DecoderBuffer& buffer, const std::string& name) {
    draco::Decoder decoder;
    try {
        auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
        if (!decoded.ok()) throwParseError(name, "Draco decoder: " + decoded.status().error_msg_string());
        std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
        if (!mesh) throwParseError(name, "Draco decoder returned no mesh");
        return mesh;
    } catch (const std::bad_alloc&) {
        // Draco sizes some arrays from counts in the stream before it can check them
        // against the data; a damaged count must not escape as a foreign exception.
        throwParseError(name, "Draco data declares more elements than memory allows");
    } catch (const std::length_error&) {
        throwParseError(name, "Draco data declares more elements than memory allows");
    }
}

} // namespace

TriangleMesh decodeDracoMesh(std::span<const std::uint8_t> bytes, const std::string& name,
                             int positionUniqueId) {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());

    // Asked first so that a point cloud gets a message saying what it is rather than the
    // decoder's generic failure.
    auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
    if (!type.ok()) throwParseError(name, "not a Draco bitstream: " + type.status().error_msg_string());
    if (type.value() == draco::POINT_CLOUD) throwParseError(name, "is a Draco point cloud, not a mesh");
    if (type.value() != draco::TRIANGULAR_MESH)
        throwParseError(name, "Draco geometry is not a triangle mesh");

    std::unique_ptr<draco::Mesh> mesh = decodeMesh(buffer, name);

    const draco::PointAttribute* position =
        positionUniqueId < 0 ? mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION)
                             : mesh->GetAttributeByUniqueId(static_cast<std::uint32_t>(positionUniqueId));
    if (!position) {
        throwParseError(name, positionUniqueId < 0 ? std::string("Draco mesh has no POSITION attribute")
                                                   : "Draco mesh has no attribute with unique id " +
                                                         std::to_string(positionUniqueId));
    }
    if (position->num_components() != 3)
        throwParseError(name, "Draco POSITION attribute has " + std::to_string(position->num_components()) +
                                  " components, expected 3");

    const std::uint32_t numPoints = mesh->num_points();
    const std::uint32_t numValues = static_cast<std::uint32_t>(position->size());
    // Ids must stay below kInvalidId, which the mesh model reserves.
    if (numPoints >= kInvalidId) throwParseError(name, "Draco mesh has too many points");

    TriangleMesh out;
    out.positions.resize(numPoints);
    for (std::uint32_t p = 0; p < numPoints; ++p) {
        const draco::AttributeValueIndex value = position->mapped_index(draco::PointIndex(p));
        double xyz[3];
        if (value.value() >= numValues || !position->ConvertValue<double>(value, 3, xyz))
            throwParseError(name, "Draco point " + std::to_string(p) + " has no valid position");
        out.positions[p] = {xyz[0], xyz[1], xyz[2]};
    }

    out.triangles.resize(mesh->num_faces());
    for (std::uint32_t f = 0; f < mesh->num_faces(); ++f) {
        const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(f));
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = face[k].value();
            if (v >= numPoints)
                throwParseError(name, "Draco face " + std::to_string(f) + " indexes point " +
                                          std::to_string(v) + " of " + std::to_string(numPoints));
            out.triangles[f][k] = v;
        }
    }
    return out;
}

ImportedMesh readDrc(std::span<const std::uint8_t> bytes, const std::string& name) {
    // A .drc point cloud is a well-formed file with no triangles: exit 1 (read, but cannot be
    // processed), as a PLY of points only. Inside a glTF triangle primitive it stays a parse
    // error of that file (decodeDracoMesh).
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
    if (type.ok() && type.value() == draco::POINT_CLOUD)
        throwMeshError(name + ": is a Draco point cloud, not a mesh (no triangles)");
    ImportedMesh result;
    result.format = "drc";
    result.mesh = decodeDracoMesh(bytes, name, -1);
    result.verticesRead = result.mesh.positions.size();
    result.facesRead = result.mesh.triangles.size();
    return result;
}

} // namespace mrmesh
