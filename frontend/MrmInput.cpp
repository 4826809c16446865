#include "frontend/MrmInput.h"

#include "api/OptionText.h"
#include "convert/MeshIO.h"
#include "format/MrmReader.h"
#include "mesh/Error.h"

#include <algorithm>
#include <cmath>

namespace mrmesh {

format::MrmFile readMrmFile(const std::string& path, std::uint64_t byteLimit) {
    const std::vector<std::uint8_t> bytes = readFileBytes(path);
    return parseMrmBytes(bytes.data(), std::size_t(std::min<std::uint64_t>(bytes.size(), byteLimit)), path);
}

format::MrmFile parseMrmBytes(const std::uint8_t* data, std::size_t size, const std::string& name) {
    format::MrmFile file;
    format::Status s = format::readMrm(data, size, file);
    if (!s.ok()) throwParseError(name, describeStatus(s));
    return file;
}

std::string describeStatus(const format::Status& s) {
    using format::StatusCode;
    const char* what = "";
    switch (s.code) {
    case StatusCode::Ok:
        return "ok";
    case StatusCode::Truncated:
        what = "truncated before its first checkpoint";
        break;
    case StatusCode::BadSignature:
        what = "not an .mrm file";
        break;
    case StatusCode::UnsupportedVersion:
        what = "unsupported format version";
        break;
    case StatusCode::UnsupportedChunk:
        what = "unsupported critical chunk";
        break;
    case StatusCode::ChecksumMismatch:
        what = "checksum mismatch (the file is corrupted)";
        break;
    case StatusCode::Invalid:
        what = "invalid stream";
        break;
    case StatusCode::LimitExceeded:
        what = "beyond a decoder limit";
        break;
    case StatusCode::BadRequest:
        what = "cannot give what was asked";
        break;
    }
    return std::string(what) + ": " + s.message;
}

decode::LodRequest lodRequest(const LodChoice& choice, double diagonal, const std::string& toleranceName) {
    decode::LodRequest request;
    if (choice.level) {
        request.mode = decode::LodMode::Level;
        request.level = *choice.level;
    } else if (choice.tolerance) {
        request.mode = decode::LodMode::Tolerance;
        request.tolerance = parseTolerance(*choice.tolerance, toleranceName).absolute(diagonal);
    } else if (choice.faces) {
        request.mode = decode::LodMode::Faces;
        request.faces = *choice.faces;
    }
    return request;
}

void prepareLod(decode::LodDecoder& decoder, const format::MrmFile& file, const decode::LodRequest& request,
                const decode::DecodeOptions& options, const std::string& path) {
    if (format::Status s = decoder.prepare(file, request, options); !s.ok()) {
        if (s.code == format::StatusCode::BadRequest || s.code == format::StatusCode::LimitExceeded)
            throwMeshError(path + ": " + s.message);
        throwParseError(path, describeStatus(s));
    }
}

TriangleMesh decodedMesh(const decode::LodDecoder& decoder) {
    TriangleMesh mesh;
    std::vector<double> positions(3 * decoder.vertexCount());
    decoder.writePositions(positions.data());
    mesh.positions.resize(decoder.vertexCount());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        mesh.positions[v] = {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]};
    mesh.triangles.resize(decoder.triangleCount());
    decoder.writeIndices(mesh.triangles.empty() ? nullptr : mesh.triangles.front().data());
    return mesh;
}

double diagonalOf(const format::Header& h) {
    const double dx = h.boxMax[0] - h.boxMin[0], dy = h.boxMax[1] - h.boxMin[1],
                 dz = h.boxMax[2] - h.boxMin[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

} // namespace mrmesh
