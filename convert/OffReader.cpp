// OFF importer (Geomview Object File Format): ascii OFF with the ST/C/N prefixes, and
// "OFF BINARY".
//
// Hand-written: no maintained library among the dependencies reads OFF with size-checked
// counts and line or byte errors (CGAL's reader does not check counts before allocating), and
// binary OFF comes in two layouts that a reader has to tell apart:
//  - Geomview's: big-endian int32 counts, float32 coordinates, and per face int32 n, n int32
//    indices, int32 colour count and that many float32s;
//  - pmp-library's (e.g. amo.off): the same records in little-endian, without the colour count.
// The byte order is the one whose counts fit the file; the face layout is the one that
// consumes the file exactly. In ascii OFF each vertex is expected on its own line: what
// follows x y z on the line (normal, colour, texture coordinates) is skipped, whichever of
// the many variants wrote it; likewise a face colour after the indices.
#include "convert/ByteReader.h"
#include "convert/FanTriangulation.h"
#include "convert/MeshIO.h"
#include "convert/TextScanner.h"

#include <optional>
#include <string_view>
#include <vector>

namespace mrmesh {

namespace {

struct OffKeyword {
    bool texcoords = false, colours = false, normals = false, fourD = false, dimension = false;
    std::size_t extraVertexFloats() const {
        return (texcoords ? 2 : 0) + (colours ? 4 : 0) + (normals ? 3 : 0);
    }
};

// [ST][C][N][4][n]OFF
std::optional<OffKeyword> parseKeyword(std::string_view k) {
    OffKeyword kw;
    auto take = [&](std::string_view prefix) {
        if (k.substr(0, prefix.size()) != prefix) return false;
        k.remove_prefix(prefix.size());
        return true;
    };
    kw.texcoords = take("ST");
    kw.colours = take("C");
    kw.normals = take("N");
    kw.fourD = take("4");
    kw.dimension = take("n");
    if (k != "OFF") return std::nullopt;
    return kw;
}

struct FaceStats {
    std::uint64_t degenerate = 0, polygons = 0;

    void addPolygon(ImportedMesh& out, const std::vector<VertexId>& corners) {
        if (corners.size() < 3) ++degenerate;
        if (corners.size() > 3) ++polygons;
        appendFan(out.mesh.triangles, corners);
    }
    void addNotes(ImportedMesh& out) const {
        if (degenerate > 0)
            out.notes.push_back(std::to_string(degenerate) + " faces with fewer than 3 corners ignored");
        if (polygons > 0) out.notes.push_back(std::to_string(polygons) + " polygons triangulated as fans");
    }
};

void readAsciiBody(TextScanner& in, ImportedMesh& out) {
    std::uint64_t nv = in.parseCount(in.requireToken("vertex count"), "vertex count");
    std::uint64_t countsLine = in.line();
    std::uint64_t nf = in.parseCount(in.requireToken("face count"), "face count");
    std::string_view ne = in.tokenOnLine(); // the edge count is optional and unused
    if (!ne.empty()) in.parseCount(ne, "edge count");
    in.skipLine();
    // The shortest vertex is "0 0 0\n" and the shortest face "0\n"; the last line may lack '\n'.
    std::uint64_t need = 0;
    if (nv >= kInvalidId || __builtin_mul_overflow(nv, 6, &need) || nf > (std::uint64_t(1) << 62) ||
        need + 2 * nf > in.remaining() + 1)
        throwParseErrorAtLine(in.name(), countsLine,
                              "vertex count " + std::to_string(nv) + " and face count " + std::to_string(nf) +
                                  " need more bytes than the file holds");
    out.verticesRead = nv;
    out.facesRead = nf;
    out.mesh.positions.resize(std::size_t(nv));
    out.mesh.triangles.reserve(std::size_t(nf));
    for (std::uint64_t i = 0; i < nv; ++i) {
        Vec3& p = out.mesh.positions[std::size_t(i)];
        for (int k = 0; k < 3; ++k) p[k] = in.parseDouble(in.requireToken("vertex coordinate"), "coordinate");
        // Normals, colours and texture coordinates follow on the same line.
        in.skipLine();
    }
    std::vector<VertexId> corners;
    FaceStats stats;
    for (std::uint64_t f = 0; f < nf; ++f) {
        std::int64_t n = in.parseInt(in.requireToken("face size"), "face size");
        if (n < 0) in.fail("negative face size " + std::to_string(n));
        if (std::uint64_t(n) > in.remaining() / 2 + 1)
            in.fail("face of " + std::to_string(n) + " corners runs past the end of the file");
        corners.clear();
        for (std::int64_t k = 0; k < n; ++k) {
            std::int64_t idx = in.parseInt(in.requireToken("face index"), "face index");
            if (idx < 0 || std::uint64_t(idx) >= nv)
                in.fail("face index " + std::to_string(idx) + " out of range (" + std::to_string(nv) +
                        " vertices)");
            corners.push_back(VertexId(idx));
        }
        // A face colour may follow the indices on the same line.
        in.skipLine();
        stats.addPolygon(out, corners);
    }
    stats.addNotes(out);
}

struct BinaryLayout {
    bool bigEndian;
    bool faceColourCount;
};

// Reads the binary body in one layout; returns the number of trailing bytes. `facesDone`
// tells how far a failing layout got.
std::uint64_t readBinaryBody(std::span<const std::uint8_t> bytes, const std::string& name, std::size_t offset,
                             const OffKeyword& kw, BinaryLayout layout, ImportedMesh& out,
                             std::uint64_t& facesDone) {
    const bool be = layout.bigEndian;
    ByteReader in(bytes, name, offset);
    std::int32_t nv = in.read<std::int32_t>(be, "vertex count");
    std::int32_t nf = in.read<std::int32_t>(be, "face count");
    in.read<std::int32_t>(be, "edge count");
    const std::uint64_t vertexBytes = 4 * (3 + kw.extraVertexFloats());
    // Every face is at least its int32 corner count.
    if (nv < 0 || nf < 0 || std::uint64_t(nv) * vertexBytes + std::uint64_t(nf) * 4 > in.remaining())
        in.failAt(offset, "vertex count " + std::to_string(nv) + " and face count " + std::to_string(nf) +
                              " do not fit the file");
    out.verticesRead = std::uint64_t(nv);
    out.facesRead = std::uint64_t(nf);
    out.mesh.positions.resize(std::size_t(nv));
    out.mesh.triangles.clear();
    out.mesh.triangles.reserve(std::size_t(nf));
    for (std::int32_t i = 0; i < nv; ++i) {
        Vec3& p = out.mesh.positions[std::size_t(i)];
        for (int k = 0; k < 3; ++k) p[k] = in.read<float>(be, "vertex");
        in.skip(4 * kw.extraVertexFloats(), "vertex");
    }
    std::vector<VertexId> corners;
    FaceStats stats;
    for (facesDone = 0; facesDone < std::uint64_t(nf); ++facesDone) {
        std::size_t faceStart = in.offset();
        std::int32_t n = in.read<std::int32_t>(be, "face");
        if (n < 0 || std::uint64_t(n) > in.remaining() / 4)
            in.failAt(faceStart,
                      "face " + std::to_string(facesDone) + " has a bad corner count " + std::to_string(n));
        corners.clear();
        for (std::int32_t k = 0; k < n; ++k) {
            std::int32_t idx = in.read<std::int32_t>(be, "face index");
            if (idx < 0 || idx >= nv)
                in.failAt(faceStart, "face " + std::to_string(facesDone) + ": index " + std::to_string(idx) +
                                         " out of range (" + std::to_string(nv) + " vertices)");
            corners.push_back(VertexId(idx));
        }
        if (layout.faceColourCount) {
            std::int32_t colours = in.read<std::int32_t>(be, "face colour count");
            if (colours < 0 || colours > 4)
                in.failAt(faceStart, "face " + std::to_string(facesDone) + " has a bad colour count " +
                                         std::to_string(colours));
            in.skip(4 * std::uint64_t(colours), "face colour");
        }
        stats.addPolygon(out, corners);
    }
    stats.addNotes(out);
    return in.remaining();
}

void readBinary(std::span<const std::uint8_t> bytes, const std::string& name, std::size_t offset,
                const OffKeyword& kw, ImportedMesh& out) {
    ByteReader header(bytes, name, offset);
    header.require(12, "binary OFF counts");
    auto fits = [&](bool be) {
        std::int64_t nv = ByteReader::load<std::int32_t>(bytes.data() + offset, be);
        std::int64_t nf = ByteReader::load<std::int32_t>(bytes.data() + offset + 4, be);
        return nv >= 0 && nf >= 0 &&
               std::uint64_t(nv) * 12 + std::uint64_t(nf) * 4 <= header.remaining() - 12;
    };
    // Geomview's specification says big-endian; fall back to little-endian writers.
    bool be = fits(true) || !fits(false);

    std::optional<Error> firstError;
    std::uint64_t firstProgress = 0;
    std::uint64_t trailingWithColours = 0;
    ImportedMesh withColours = out;
    try {
        trailingWithColours = readBinaryBody(bytes, name, offset, kw, {be, true}, withColours, firstProgress);
        if (trailingWithColours == 0) {
            out = std::move(withColours);
            return;
        }
    } catch (const Error& e) {
        firstError = e;
    }
    std::uint64_t secondProgress = 0;
    try {
        ImportedMesh without = out;
        std::uint64_t trailing =
            readBinaryBody(bytes, name, offset, kw, {be, false}, without, secondProgress);
        if (trailing == 0 || firstError) {
            out = std::move(without);
            out.notes.push_back("binary OFF without per-face colour counts (pmp-library layout)");
            if (trailing > 0) out.notes.push_back(std::to_string(trailing) + " trailing bytes ignored");
            return;
        }
    } catch (const Error& e) {
        if (!firstError || secondProgress > firstProgress) throw;
        throw *firstError;
    }
    out = std::move(withColours);
    out.notes.push_back(std::to_string(trailingWithColours) + " trailing bytes ignored");
}

} // namespace

ImportedMesh readOff(std::span<const std::uint8_t> bytes, const std::string& name) {
    ImportedMesh out;
    TextScanner in(bytes, name, '#');
    std::string_view keyword = in.nextToken();
    std::optional<OffKeyword> kw = parseKeyword(keyword);
    if (!kw) in.fail("not an OFF file (expected an OFF keyword, found '" + TextScanner::show(keyword) + "')");
    if (kw->fourD) in.fail("4D OFF files are not supported");
    if (kw->dimension) {
        std::uint64_t dim = in.parseCount(in.requireToken("dimension"), "dimension");
        if (dim != 3)
            in.fail("only 3-dimensional OFF files are supported (dimension " + std::to_string(dim) + ")");
    }
    std::string_view next = in.tokenOnLine();
    if (next == "BINARY") {
        in.skipLine();
        out.format = "off binary";
        readBinary(bytes, name, in.offset(), *kw, out);
    } else {
        out.format = "off";
        // Without BINARY the counts may already be on the keyword line.
        TextScanner body(bytes, name, '#', in.offset() - next.size(), in.line());
        readAsciiBody(body, out);
    }
    if (kw->extraVertexFloats() > 0)
        out.notes.push_back("per-vertex normals, colours or texture coordinates ignored");
    return out;
}

} // namespace mrmesh
