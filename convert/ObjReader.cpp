// Wavefront OBJ importer: positions ("v") and faces ("f"); everything else is ignored.
//
// Hand-written rather than tinyobjloader (2.0rc10): its number parser is not correctly
// rounded (about 60% of %.17g doubles read back off by an ulp, so the exporters' round trip
// would not be exact), a malformed number silently becomes 0, a zero or out-of-range index
// gives no error and no line number, and its triangulation reads vertex data through
// unchecked indices. Here every number goes through std::from_chars and every index is
// checked, with the line in the error.
#include "convert/FanTriangulation.h"
#include "convert/MeshIO.h"
#include "convert/TextScanner.h"

#include <string_view>
#include <vector>

namespace mrmesh {

namespace {

struct IgnoredCounts {
    std::uint64_t normals = 0, texcoords = 0, materials = 0, lines = 0, points = 0, other = 0,
                  degenerateFaces = 0;
};

} // namespace

ImportedMesh readObj(std::span<const std::uint8_t> bytes, const std::string& name) {
    ImportedMesh out;
    out.format = "obj";
    TextScanner in(bytes, name, '#');
    std::vector<Vec3>& positions = out.mesh.positions;
    IgnoredCounts ignored;
    std::vector<VertexId> corners;
    // Positive indices may refer to vertices defined later in the file, so they are checked
    // once all vertices are known; the first offender's line is kept for the message.
    std::uint64_t largestIndex = 0, largestIndexLine = 0;

    while (!in.atEnd()) {
        std::string_view keyword = in.tokenOnLine();
        if (keyword.empty()) {
            in.skipLine();
        } else if (keyword == "v") {
            Vec3 p;
            for (int k = 0; k < 3; ++k) {
                std::string_view t = in.tokenOnLine();
                if (t.empty()) in.fail("vertex needs 3 coordinates");
                p[k] = in.parseDouble(t, "coordinate");
            }
            // A 4th value (w) or 3 more (vertex colour) may follow; neither affects the shape.
            positions.push_back(p);
            in.skipLine();
        } else if (keyword == "f") {
            corners.clear();
            for (std::string_view t = in.tokenOnLine(); !t.empty(); t = in.tokenOnLine()) {
                // "v", "v/vt", "v//vn" or "v/vt/vn": only the position index matters.
                std::string_view v = t.substr(0, t.find('/'));
                std::int64_t index = in.parseInt(v, "face index");
                std::int64_t resolved;
                if (index > 0) {
                    resolved = index - 1;
                    if (std::uint64_t(index) > largestIndex) {
                        largestIndex = std::uint64_t(index);
                        largestIndexLine = in.line();
                    }
                } else if (index < 0) {
                    // Relative: -1 is the latest vertex defined so far.
                    resolved = std::int64_t(positions.size()) + index;
                    if (resolved < 0)
                        in.fail("relative face index " + std::to_string(index) +
                                " points before the first vertex (" + std::to_string(positions.size()) +
                                " defined so far)");
                } else {
                    in.fail("face index 0 (OBJ indices start at 1)");
                }
                if (resolved >= std::int64_t(kInvalidId))
                    in.fail("face index " + std::to_string(index) + " too large");
                corners.push_back(VertexId(resolved));
            }
            ++out.facesRead;
            if (corners.size() < 3)
                ++ignored.degenerateFaces;
            else
                appendFan(out.mesh.triangles, corners);
            in.skipLine();
        } else {
            if (keyword == "vn")
                ++ignored.normals;
            else if (keyword == "vt" || keyword == "vp")
                ++ignored.texcoords;
            else if (keyword == "mtllib" || keyword == "usemtl")
                ++ignored.materials;
            else if (keyword == "l")
                ++ignored.lines;
            else if (keyword == "p")
                ++ignored.points;
            else if (keyword != "o" && keyword != "g" && keyword != "s")
                ++ignored.other;
            in.skipLine();
        }
    }

    if (largestIndex > positions.size())
        throwParseErrorAtLine(name, largestIndexLine,
                              "face index " + std::to_string(largestIndex) + " out of range (" +
                                  std::to_string(positions.size()) + " vertices)");
    out.verticesRead = positions.size();

    auto note = [&](std::uint64_t n, const char* what) {
        if (n > 0) out.notes.push_back(std::to_string(n) + " " + what + " ignored");
    };
    note(ignored.normals, "normals (vn)");
    note(ignored.texcoords, "texture coordinates (vt/vp)");
    note(ignored.materials, "material statements (mtllib/usemtl; .mtl files are not read)");
    note(ignored.lines, "line elements (l)");
    note(ignored.points, "point elements (p)");
    note(ignored.other, "unknown statements");
    note(ignored.degenerateFaces, "faces with fewer than 3 corners");
    if (out.mesh.triangles.size() != out.facesRead - ignored.degenerateFaces)
        out.notes.push_back("polygons triangulated as fans");
    return out;
}

} // namespace mrmesh
