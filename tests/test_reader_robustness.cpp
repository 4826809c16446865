// Every reader on every truncated prefix and on byte-flipped copies of small valid files:
// each call must return a mesh whose indices are in range, or throw mrmesh::Error. Anything
// else (another exception, a crash, a sanitizer report, a hang) fails.
#include "convert/MeshIO.h"
#include "convert/MeshWriters.h"
#include "support/ReaderTestUtil.h"
#include "support/Shapes.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <functional>
#include <random>

using namespace mrmesh;
using namespace mrmesh::test;

namespace {

using Reader = std::function<ImportedMesh(std::span<const std::uint8_t>)>;

// True when the reader behaved: returned a consistent mesh or threw mrmesh::Error.
bool behaves(const Reader& read, std::span<const std::uint8_t> bytes, std::string& what) {
    try {
        ImportedMesh m = read(bytes);
        if (!indicesInRange(m)) {
            what = "returned a triangle index out of range";
            return false;
        }
        if (m.verticesRead != m.mesh.positions.size() && m.format.rfind("stl", 0) != 0) {
            what = "verticesRead differs from the positions returned";
            return false;
        }
    } catch (const Error&) {
    } catch (const std::exception& e) {
        what = std::string("threw a std::exception that is not mrmesh::Error: ") + e.what();
        return false;
    }
    return true;
}

void checkEveryPrefix(const Reader& read, const std::vector<std::uint8_t>& file) {
    std::string what;
    for (std::size_t n = 0; n <= file.size(); ++n) {
        // An exact-size copy, so reading past the prefix is a heap overflow under ASan.
        std::vector<std::uint8_t> prefix(file.begin(), file.begin() + std::ptrdiff_t(n));
        if (!behaves(read, prefix, what)) FAIL("prefix of " << n << " bytes: " << what);
    }
}

void checkFlippedCopies(const Reader& read, const std::vector<std::uint8_t>& file, int copies,
                        unsigned seed) {
    std::mt19937 rng(seed);
    std::string what;
    for (int c = 0; c < copies; ++c) {
        std::vector<std::uint8_t> copy = file;
        int flips = 1 + int(rng() % 4);
        for (int f = 0; f < flips; ++f) {
            std::size_t at = rng() % copy.size();
            // Half the flips put in characters that matter to the parsers.
            static const char interesting[] = "0123456789-+.e \n#/\xff\x7f\x80";
            copy[at] = (rng() & 1) ? std::uint8_t(rng())
                                   : std::uint8_t(interesting[rng() % (sizeof interesting - 1)]);
        }
        if (!behaves(read, copy, what)) FAIL("flipped copy " << c << " (seed " << seed << "): " << what);
    }
}

void checkReader(const Reader& read, const std::vector<std::uint8_t>& file, unsigned seed) {
    // The unmodified file must read: the mutations start from a valid input.
    REQUIRE_NOTHROW(read(file));
    checkEveryPrefix(read, file);
    checkFlippedCopies(read, file, 300, seed);
}

// Small enough that every prefix can be tried quickly.
TriangleMesh smallMesh() {
    return icosphere(1);
}

std::vector<std::uint8_t> asciiPly() {
    return bytesOf("ply\nformat ascii 1.0\ncomment c\nelement vertex 5\nproperty float x\nproperty float y\n"
                   "property list uchar float extra\nproperty float z\nelement face 3\n"
                   "property list uchar int vertex_indices\nproperty uchar q\nend_header\n"
                   "0 0 0 0\n1 0 1 5 0\n1 1 2 5 6 0\n0 1 0 0\n0.5 0.5 0 1\n"
                   "4 0 1 2 3 1\n3 0 1 4 2\n3 1 2 4 3\n");
}

std::vector<std::uint8_t> bigEndianPly() {
    BinaryBuilder b(true);
    b.text("ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty float x\nproperty double y\n"
           "property float z\nproperty list short uint8 extra\nelement face 2\n"
           "property list uint int16 vertex_indices\nend_header\n");
    for (int i = 0; i < 4; ++i)
        b.put(float(i & 1))
            .put(double(i >> 1))
            .put(float(i) * 0.25f)
            .put(std::int16_t(1))
            .put(std::uint8_t(i));
    b.put(std::uint32_t(3)).put(std::int16_t(0)).put(std::int16_t(1)).put(std::int16_t(2));
    b.put(std::uint32_t(4))
        .put(std::int16_t(0))
        .put(std::int16_t(1))
        .put(std::int16_t(3))
        .put(std::int16_t(2));
    return b.bytes;
}

std::vector<std::uint8_t> binaryOff(const TriangleMesh& m, bool bigEndian, bool colourCounts) {
    BinaryBuilder b(bigEndian);
    b.text("OFF BINARY\n").put(std::int32_t(m.positions.size())).put(std::int32_t(m.triangles.size())).put(0);
    for (const Vec3& p : m.positions) b.put(float(p.x)).put(float(p.y)).put(float(p.z));
    for (const Triangle& t : m.triangles) {
        b.put(3).put(std::int32_t(t[0])).put(std::int32_t(t[1])).put(std::int32_t(t[2]));
        if (colourCounts) b.put(0);
    }
    return b.bytes;
}

std::vector<std::uint8_t> asciiStl(const TriangleMesh& m) {
    std::string s = "solid s\n";
    for (const Triangle& t : m.triangles) {
        s += " facet normal 0 0 1\n  outer loop\n";
        for (VertexId v : t) {
            const Vec3& p = m.positions[v];
            s += "   vertex " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) +
                 "\n";
        }
        s += "  endloop\n endfacet\n";
    }
    return bytesOf(s + "endsolid s\n");
}

std::vector<std::uint8_t> binaryStl(const TriangleMesh& m) {
    BinaryBuilder b(false);
    b.text("solid looks like ascii but is binary" + std::string(44, ' '))
        .put(std::uint32_t(m.triangles.size()));
    for (const Triangle& t : m.triangles) {
        for (int k = 0; k < 3; ++k) b.put(0.0f);
        for (VertexId v : t)
            b.put(float(m.positions[v].x)).put(float(m.positions[v].y)).put(float(m.positions[v].z));
        b.put(std::uint16_t(0));
    }
    return b.bytes;
}

const Reader kObj = [](std::span<const std::uint8_t> b) { return readObj(b, "r.obj"); };
const Reader kPly = [](std::span<const std::uint8_t> b) { return readPly(b, "r.ply"); };
const Reader kOff = [](std::span<const std::uint8_t> b) { return readOff(b, "r.off"); };
const Reader kStl = [](std::span<const std::uint8_t> b) { return readStl(b, "r.stl"); };

} // namespace

TEST_CASE("objReaderSurvivesTruncationAndByteFlips") {
    std::vector<std::uint8_t> file;
    std::string shared = requireSharedMesh("cat_head.obj");
    if (!shared.empty())
        file = readFileBytes(shared);
    else
        file = encodeObj(smallMesh());
    checkReader(kObj, file, 1);
    checkReader(kObj,
                bytesOf("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1 4/1/1\n"
                        "f -4//1 -3//1 -1//1\n"),
                2);
}

TEST_CASE("plyReaderSurvivesTruncationAndByteFlips") {
    checkReader(kPly, asciiPly(), 3);
    checkReader(kPly, encodePly(smallMesh()), 4);
    checkReader(kPly, bigEndianPly(), 5);
}

TEST_CASE("offReaderSurvivesTruncationAndByteFlips") {
    TriangleMesh m = smallMesh();
    checkReader(kOff, encodeOff(m), 6);
    checkReader(kOff,
                bytesOf("COFF\n# c\n4 2 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n1 1 0 1 1 1 1\n0 1 0 1 1 1 1\n"
                        "4 0 1 2 3 255 0 0\n3 0 2 3\n"),
                7);
    checkReader(kOff, binaryOff(m, true, true), 8);
    checkReader(kOff, binaryOff(m, false, false), 9);
}

TEST_CASE("stlReaderSurvivesTruncationAndByteFlips") {
    TriangleMesh m = tetrahedron();
    checkReader(kStl, asciiStl(m), 10);
    checkReader(kStl, binaryStl(m), 11);
}
