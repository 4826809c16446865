// The .mrm side of the CLI: reading files, describing their status and checkpoints.
#include "cli/MrmInput.h"

#include "cli/Tolerance.h"
#include "convert/MeshIO.h"
#include "format/MrmReader.h"
#include "mesh/Error.h"

#include <cmath>

namespace mrmesh::cli {

format::MrmFile readMrmFile(const std::string& path, std::uint64_t byteLimit) {
    std::vector<std::uint8_t> bytes = readFileBytes(path);
    if (bytes.size() > byteLimit) bytes.resize(std::size_t(byteLimit));
    format::MrmFile file;
    format::Status s = format::readMrm(bytes.data(), bytes.size(), file);
    if (!s.ok()) throwParseError(path, describeStatus(s));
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

nlohmann::json checkpointsJson(const format::Vector<format::Checkpoint>& checkpoints) {
    nlohmann::json list = nlohmann::json::array();
    for (const format::Checkpoint& c : checkpoints)
        list.push_back({{"coefficients", c.coefficients},
                        {"faces", c.faces},
                        {"vertices", c.vertices},
                        {"bytes", c.endOffset},
                        {"level", c.level == format::kNoLevel ? -1 : int(c.level)},
                        {"error_bound", c.errorBound}});
    return list;
}

std::array<CLI::Option*, 3> addLodOptions(CLI::App& cmd, LodChoice& choice) {
    CLI::Option* level =
        cmd.add_option("--level", choice.level, "Uniform subdivision level j (0 = base complex)");
    CLI::Option* tolerance =
        cmd.add_option("--tolerance", choice.tolerance,
                       "Smallest prefix whose bound meets this: absolute, or % of the diagonal");
    CLI::Option* faces =
        cmd.add_option("--faces", choice.faces, "Largest checkpoint with at most this many faces");
    level->excludes(tolerance, faces);
    tolerance->excludes(faces);
    return {level, tolerance, faces};
}

decode::LodRequest lodRequest(const LodChoice& choice, double diagonal) {
    decode::LodRequest request;
    if (choice.level) {
        request.mode = decode::LodMode::Level;
        request.level = *choice.level;
    } else if (choice.tolerance) {
        request.mode = decode::LodMode::Tolerance;
        request.tolerance = parseTolerance(*choice.tolerance, "--tolerance").absolute(diagonal);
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

} // namespace mrmesh::cli
