#include "convert/MeshWriters.h"

#include <algorithm>
#include <cmath>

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

std::vector<std::uint8_t> encodeColoredPly(const ColoredMesh& c) {
    const TriangleMesh& mesh = c.mesh;
    std::string out;
    out.reserve(256 + 12 * mesh.positions.size() + 16 * mesh.triangles.size() + 11 * c.edges.size());
    append(out, "ply\nformat binary_little_endian 1.0\ncomment mrmesh debug stage\nelement vertex ");
    appendNumber(out, std::uint64_t(mesh.positions.size()));
    append(out, "\nproperty float x\nproperty float y\nproperty float z\nelement face ");
    appendNumber(out, std::uint64_t(mesh.triangles.size()));
    append(out, "\nproperty list uchar uint vertex_indices\nproperty uchar red\nproperty uchar green\n"
                "property uchar blue\n");
    if (!c.edges.empty()) {
        append(out, "element edge ");
        appendNumber(out, std::uint64_t(c.edges.size()));
        append(out, "\nproperty int vertex1\nproperty int vertex2\nproperty uchar red\nproperty uchar green\n"
                    "property uchar blue\n");
    }
    append(out, "end_header\n");
    for (const Vec3& p : mesh.positions)
        for (int k = 0; k < 3; ++k) appendLittleEndian(out, float(p[k]));
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        out.push_back(char(3));
        for (VertexId v : mesh.triangles[f]) appendLittleEndian(out, std::uint32_t(v));
        Rgb rgb = f < c.faceColors.size() ? c.faceColors[f] : Rgb{200, 200, 200};
        for (std::uint8_t x : rgb) out.push_back(char(x));
    }
    for (std::size_t e = 0; e < c.edges.size(); ++e) {
        for (VertexId v : c.edges[e]) appendLittleEndian(out, std::int32_t(v));
        Rgb rgb = e < c.edgeColors.size() ? c.edgeColors[e] : Rgb{0, 0, 0};
        for (std::uint8_t x : rgb) out.push_back(char(x));
    }
    return toBytes(out);
}

Rgb paletteColor(std::uint32_t index) {
    // HSV with hue stepped by the golden ratio: neighbouring ids get distant hues.
    double h = std::fmod(0.11 + 0.6180339887498949 * index, 1.0) * 6.0;
    double s = index % 2 ? 0.55 : 0.75, v = index % 3 == 0 ? 0.95 : 0.85;
    int sector = int(h);
    double f = h - sector, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    double r = v, g = t, b = p;
    switch (sector % 6) {
    case 1:
        r = q, g = v, b = p;
        break;
    case 2:
        r = p, g = v, b = t;
        break;
    case 3:
        r = p, g = q, b = v;
        break;
    case 4:
        r = t, g = p, b = v;
        break;
    case 5:
        r = v, g = p, b = q;
        break;
    default:
        break;
    }
    auto byte = [](double x) { return std::uint8_t(std::lround(std::clamp(x, 0.0, 1.0) * 255)); };
    return {byte(r), byte(g), byte(b)};
}

} // namespace mrmesh
