// The .mrm side of the CLI: reading files, describing their status and checkpoints.
#include "cli/MrmInput.h"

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

double diagonalOf(const format::Header& h) {
    const double dx = h.boxMax[0] - h.boxMin[0], dy = h.boxMax[1] - h.boxMin[1],
                 dz = h.boxMax[2] - h.boxMin[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

} // namespace mrmesh::cli
