// STL importer, binary and ascii. The result is the triangle soup as stored: three vertices
// per facet, nothing welded (the cleaning pass welds exact duplicates).
//
// Hand-written: the format is trivial, and telling binary from ascii needs care that general
// libraries skip, since many binary files begin their 80-byte header with "solid". A file is
// binary when its size is exactly 84 + 50 * (facet count at byte 80); otherwise it is ascii if
// it begins with "solid" and holds only text, and a truncated or padded binary file if not.
#include "convert/ByteReader.h"
#include "convert/MeshIO.h"
#include "convert/TextScanner.h"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace mrmesh {

namespace {

constexpr std::uint64_t kBinaryHeaderBytes = 84; // 80-byte header + uint32 facet count
constexpr std::uint64_t kBinaryFacetBytes = 50;  // normal, 3 vertices (12 float32) + uint16 attribute

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower((unsigned char)x) == std::tolower((unsigned char)y);
           });
}

ImportedMesh readBinaryStl(std::span<const std::uint8_t> bytes, const std::string& name,
                           std::uint64_t facets) {
    ImportedMesh out;
    out.format = "stl binary";
    std::uint64_t expected = kBinaryHeaderBytes + kBinaryFacetBytes * facets;
    if (bytes.size() < expected)
        throwParseErrorAtByte(name, bytes.size(),
                              "truncated binary STL: " + std::to_string(facets) + " facets need " +
                                  std::to_string(expected) + " bytes, the file has " +
                                  std::to_string(bytes.size()));
    if (bytes.size() > expected)
        out.notes.push_back(std::to_string(bytes.size() - expected) +
                            " trailing bytes after the facets ignored");
    out.facesRead = facets;
    out.verticesRead = 3 * facets;
    out.mesh.positions.reserve(std::size_t(3 * facets));
    out.mesh.triangles.reserve(std::size_t(facets));
    ByteReader in(bytes, name, kBinaryHeaderBytes);
    for (std::uint64_t f = 0; f < facets; ++f) {
        in.skip(12, "facet normal");
        VertexId first = VertexId(out.mesh.positions.size());
        for (int v = 0; v < 3; ++v) {
            Vec3 p;
            for (int k = 0; k < 3; ++k) p[k] = in.read<float>(false, "facet vertex");
            out.mesh.positions.push_back(p);
        }
        in.skip(2, "facet attribute");
        out.mesh.triangles.push_back({first, first + 1, first + 2});
    }
    out.notes.push_back("facet normals and attributes ignored");
    return out;
}

ImportedMesh readAsciiStl(std::span<const std::uint8_t> bytes, const std::string& name) {
    ImportedMesh out;
    out.format = "stl ascii";
    TextScanner in(bytes, name);
    auto expect = [&](std::string_view word) {
        std::string_view t = in.nextToken();
        if (!equalsIgnoreCase(t, word))
            in.fail("expected '" + std::string(word) + "', found '" + TextScanner::show(t) + "'");
    };
    std::uint64_t polygons = 0;
    // A file may hold several solids one after another.
    for (std::string_view t = in.nextToken(); !t.empty(); t = in.nextToken()) {
        if (!equalsIgnoreCase(t, "solid")) in.fail("expected 'solid', found '" + TextScanner::show(t) + "'");
        in.skipLine(); // the solid's name
        for (;;) {
            std::string_view w = in.requireToken("'facet' or 'endsolid'");
            if (equalsIgnoreCase(w, "endsolid")) {
                in.skipLine();
                break;
            }
            if (!equalsIgnoreCase(w, "facet"))
                in.fail("expected 'facet' or 'endsolid', found '" + TextScanner::show(w) + "'");
            expect("normal");
            for (int k = 0; k < 3; ++k)
                in.parseDouble(in.requireToken("normal component"), "normal component");
            expect("outer");
            expect("loop");
            VertexId first = VertexId(out.mesh.positions.size());
            std::uint64_t corners = 0;
            for (;;) {
                std::string_view v = in.requireToken("'vertex' or 'endloop'");
                if (equalsIgnoreCase(v, "endloop")) break;
                if (!equalsIgnoreCase(v, "vertex"))
                    in.fail("expected 'vertex' or 'endloop', found '" + TextScanner::show(v) + "'");
                Vec3 p;
                for (int k = 0; k < 3; ++k)
                    p[k] = in.parseDouble(in.requireToken("vertex coordinate"), "coordinate");
                if (out.mesh.positions.size() >= kInvalidId) in.fail("too many vertices");
                out.mesh.positions.push_back(p);
                ++corners;
            }
            if (corners < 3) in.fail("facet with " + std::to_string(corners) + " vertices");
            // The format says three; a few exporters write planar polygons, kept as fans.
            if (corners > 3) ++polygons;
            for (VertexId i = 1; i + 1 < corners; ++i)
                out.mesh.triangles.push_back({first, first + i, first + i + 1});
            expect("endfacet");
            ++out.facesRead;
        }
    }
    out.verticesRead = out.mesh.positions.size();
    out.notes.push_back("facet normals ignored");
    if (polygons > 0)
        out.notes.push_back(std::to_string(polygons) +
                            " facets with more than 3 vertices triangulated as fans");
    return out;
}

bool startsWithSolid(std::span<const std::uint8_t> bytes) {
    std::size_t i = 0;
    while (i < bytes.size() && std::isspace(bytes[i])) ++i;
    std::string_view rest(reinterpret_cast<const char*>(bytes.data()) + i, bytes.size() - i);
    return rest.size() >= 5 && equalsIgnoreCase(rest.substr(0, 5), "solid");
}

// Binary data after the header is almost never free of control characters, while ascii STL
// holds none; this tells a truncated binary file whose header says "solid" from ascii.
bool looksLikeText(std::span<const std::uint8_t> bytes) {
    for (std::size_t i = kBinaryHeaderBytes - 4; i < bytes.size(); ++i) {
        std::uint8_t c = bytes[i];
        if (c < 32 && c != '\t' && c != '\n' && c != '\r' && c != '\v' && c != '\f') return false;
    }
    return true;
}

} // namespace

ImportedMesh readStl(std::span<const std::uint8_t> bytes, const std::string& name) {
    if (bytes.size() >= kBinaryHeaderBytes) {
        std::uint64_t facets = ByteReader::load<std::uint32_t>(bytes.data() + 80, false);
        if (kBinaryHeaderBytes + kBinaryFacetBytes * facets == bytes.size())
            return readBinaryStl(bytes, name, facets);
        if (!startsWithSolid(bytes) || !looksLikeText(bytes)) return readBinaryStl(bytes, name, facets);
    } else if (!startsWithSolid(bytes)) {
        throwParseErrorAtByte(name, bytes.size(),
                              "too short for a binary STL (84-byte header) and not ascii STL");
    }
    return readAsciiStl(bytes, name);
}

} // namespace mrmesh
