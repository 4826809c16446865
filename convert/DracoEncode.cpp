#include "convert/DracoEncode.h"
#include "mesh/Error.h"

#include <draco/compression/encode.h>
#include <draco/core/encoder_buffer.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrmesh {

double dracoPositionError(double range, int bits) {
    if (bits <= 0) return 0;
    const double steps = std::ldexp(1.0, bits) - 1.0;
    return std::sqrt(3.0) * range / (2.0 * steps);
}

DracoQuantization chooseDracoBits(double range, double maxError) {
    DracoQuantization q;
    // Fewer than 8 bits would be legal but would turn a 1% level into a blocky one for the
    // sake of a few bytes; callers asking for a fraction of a bound never need fewer anyway
    // unless the bound is huge, and 8 bits keeps such levels recognisable.
    for (int bits = 8; bits <= 30; ++bits) {
        q.bits = bits;
        q.error = dracoPositionError(range, bits);
        if (q.error <= maxError) return q;
    }
    q.met = false;
    return q;
}

double positionRange(std::span<const float> xyz) {
    double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[3] = {-lo[0], -lo[1], -lo[2]};
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], double(xyz[i + k]));
            hi[k] = std::max(hi[k], double(xyz[i + k]));
        }
    double range = 0;
    for (int k = 0; k < 3; ++k)
        if (hi[k] >= lo[k]) range = std::max(range, hi[k] - lo[k]);
    return range;
}

namespace {

int addFloatAttribute(draco::Mesh& mesh, draco::GeometryAttribute::Type type, std::span<const float> values,
                      int components = 3) {
    draco::GeometryAttribute ga;
    ga.Init(type, nullptr, std::int8_t(components), draco::DT_FLOAT32, false, sizeof(float) * components, 0);
    const std::uint32_t n = std::uint32_t(values.size() / components);
    const int id = mesh.AddAttribute(ga, true, n);
    draco::PointAttribute* attribute = mesh.attribute(id);
    for (std::uint32_t v = 0; v < n; ++v)
        attribute->SetAttributeValue(draco::AttributeValueIndex(v), &values[components * v]);
    return id;
}

} // namespace

DracoEncoded encodeDraco(std::span<const float> positions, std::span<const float> normals,
                         std::span<const std::uint32_t> indices, int positionBits,
                         std::span<const float> texcoords) {
    draco::Mesh mesh;
    const std::uint32_t n = std::uint32_t(positions.size() / 3);
    mesh.set_num_points(n);
    const int positionIndex = addFloatAttribute(mesh, draco::GeometryAttribute::POSITION, positions);
    int normalIndex = -1;
    if (!normals.empty()) normalIndex = addFloatAttribute(mesh, draco::GeometryAttribute::NORMAL, normals);
    int texcoordIndex = -1;
    if (!texcoords.empty())
        texcoordIndex = addFloatAttribute(mesh, draco::GeometryAttribute::TEX_COORD, texcoords, 2);
    mesh.SetNumFaces(indices.size() / 3);
    for (std::size_t f = 0; f < indices.size() / 3; ++f)
        mesh.SetFace(draco::FaceIndex(std::uint32_t(f)),
                     {draco::PointIndex(indices[3 * f]), draco::PointIndex(indices[3 * f + 1]),
                      draco::PointIndex(indices[3 * f + 2])});

    draco::Encoder encoder;
    if (positionBits > 0) encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, positionBits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, kDracoNormalBits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, kDracoTexcoordBits);
    // Edgebreaker (speed 5, Draco's default trade-off): the point of Draco is size.
    encoder.SetEncodingMethod(draco::MESH_EDGEBREAKER_ENCODING);
    draco::EncoderBuffer buffer;
    const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
    if (!status.ok()) throwMeshError("Draco encoder: " + status.error_msg_string());

    DracoEncoded out;
    out.bytes.assign(buffer.data(), buffer.data() + buffer.size());
    out.positionId = int(mesh.attribute(positionIndex)->unique_id());
    if (normalIndex >= 0) out.normalId = int(mesh.attribute(normalIndex)->unique_id());
    if (texcoordIndex >= 0) out.texcoordId = int(mesh.attribute(texcoordIndex)->unique_id());
    return out;
}

std::vector<std::uint8_t> encodeDrc(const TriangleMesh& mesh, int positionBits) {
    std::vector<float> positions;
    positions.reserve(3 * mesh.positions.size());
    for (const Vec3& p : mesh.positions)
        for (int k = 0; k < 3; ++k) positions.push_back(float(p[k]));
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
    return encodeDraco(positions, {}, indices, positionBits).bytes;
}

} // namespace mrmesh
