#include "convert/MeshWriters.h"

#include "convert/ByteReader.h"

#include <charconv>
#include <cstring>
#include <string>
#include <string_view>

namespace mrmesh {

namespace {

void append(std::string& out, std::string_view s) {
    out += s;
}

void appendNumber(std::string& out, double v) {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    (void)ec; // 32 characters always hold a shortest-form double
    out.append(buf, end);
}

void appendNumber(std::string& out, std::uint64_t v) {
    char buf[24];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    (void)ec;
    out.append(buf, end);
}

void appendPositionLine(std::string& out, const Vec3& p) {
    for (int k = 0; k < 3; ++k) {
        out.push_back(' ');
        appendNumber(out, p[k]);
    }
    out.push_back('\n');
}

template <class T> void appendLittleEndian(std::string& out, T value) {
    std::uint8_t buf[sizeof(T)];
    std::memcpy(buf, &value, sizeof(T));
    if (ByteReader::hostIsBigEndian())
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(buf[i], buf[sizeof(T) - 1 - i]);
    out.append(reinterpret_cast<const char*>(buf), sizeof(T));
}

// Built in a std::string: GCC 12 gives false -Wstringop-overflow warnings on appending to an
// empty std::vector<uint8_t>.
std::vector<std::uint8_t> toBytes(const std::string& s) {
    return std::vector<std::uint8_t>(s.begin(), s.end());
}

} // namespace

std::vector<std::uint8_t> encodeObj(const TriangleMesh& mesh) {
    std::string out;
    out.reserve(64 + 40 * mesh.positions.size() + 24 * mesh.triangles.size());
    append(out, "# mrmesh\n");
    for (const Vec3& p : mesh.positions) {
        out.push_back('v');
        appendPositionLine(out, p);
    }
    for (const Triangle& t : mesh.triangles) {
        out.push_back('f');
        for (VertexId v : t) {
            out.push_back(' ');
            appendNumber(out, std::uint64_t(v) + 1);
        }
        out.push_back('\n');
    }
    return toBytes(out);
}

std::vector<std::uint8_t> encodePly(const TriangleMesh& mesh) {
    std::string out;
    out.reserve(256 + 24 * mesh.positions.size() + 13 * mesh.triangles.size());
    append(out, "ply\nformat binary_little_endian 1.0\ncomment mrmesh\nelement vertex ");
    appendNumber(out, std::uint64_t(mesh.positions.size()));
    append(out, "\nproperty double x\nproperty double y\nproperty double z\nelement face ");
    appendNumber(out, std::uint64_t(mesh.triangles.size()));
    append(out, "\nproperty list uchar uint vertex_indices\nend_header\n");
    for (const Vec3& p : mesh.positions)
        for (int k = 0; k < 3; ++k) appendLittleEndian(out, p[k]);
    for (const Triangle& t : mesh.triangles) {
        out.push_back(char(3));
        for (VertexId v : t) appendLittleEndian(out, std::uint32_t(v));
    }
    return toBytes(out);
}

std::vector<std::uint8_t> encodeOff(const TriangleMesh& mesh) {
    std::string out;
    out.reserve(64 + 40 * mesh.positions.size() + 24 * mesh.triangles.size());
    append(out, "OFF\n");
    appendNumber(out, std::uint64_t(mesh.positions.size()));
    out.push_back(' ');
    appendNumber(out, std::uint64_t(mesh.triangles.size()));
    append(out, " 0\n");
    for (const Vec3& p : mesh.positions) appendPositionLine(out, p);
    for (const Triangle& t : mesh.triangles) {
        out.push_back('3');
        for (VertexId v : t) {
            out.push_back(' ');
            appendNumber(out, std::uint64_t(v));
        }
        out.push_back('\n');
    }
    return toBytes(out);
}

} // namespace mrmesh
