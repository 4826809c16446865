#include "convert/MeshIO.h"
#include "support/ReaderTestUtil.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

using namespace mrmesh;
using namespace mrmesh::test;

namespace {

// A binary file with odd types: mixed double and float coordinates, a signed char and a list
// property inside the vertex element, an extra element with a list between vertex and face,
// ushort list counts with int16 indices, and another list after the indices in each face.
std::vector<std::uint8_t> oddBinaryPly(bool bigEndian) {
    BinaryBuilder b(bigEndian);
    b.text(std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
           " 1.0\n"
           "comment odd types on purpose\n"
           "obj_info nothing\n"
           "element vertex 4\n"
           "property double x\n"
           "property int8 flag\n"
           "property float y\n"
           "property list uint8 float32 extra\n"
           "property float64 z\n"
           "element edge 2\n"
           "property list int32 uint16 pair\n"
           "property uchar weight\n"
           "element face 2\n"
           "property uint32 tag\n"
           "property list ushort short vertex_indices\n"
           "property list char double uv\n"
           "end_header\n");
    int i = 0;
    for (const Vec3& p : kKnownPositions) {
        b.put(double(p.x)).put(std::int8_t(-i)).put(float(p.y));
        b.put(std::uint8_t(i));
        for (int k = 0; k < i; ++k) b.put(float(k));
        b.put(double(p.z));
        ++i;
    }
    for (int e = 0; e < 2; ++e)
        b.put(std::int32_t(2)).put(std::uint16_t(e)).put(std::uint16_t(e + 1)).put(std::uint8_t(7));
    b.put(std::uint32_t(99)).put(std::uint16_t(4));
    for (std::int16_t v : {0, 1, 2, 3}) b.put(v);
    b.put(std::int8_t(2)).put(0.5).put(0.25);
    b.put(std::uint32_t(98)).put(std::uint16_t(3));
    for (std::int16_t v : {3, 2, 1}) b.put(v);
    b.put(std::int8_t(0));
    return b.bytes;
}

ImportedMesh readPlyText(const std::string& text) {
    auto bytes = bytesOf(text);
    return readPly(bytes, "t.ply");
}

const char* kAsciiHeader = "ply\n"
                           "format ascii 1.0\n"
                           "comment made by hand\n"
                           "element vertex 4\n"
                           "property float x\n"
                           "property float y\n"
                           "property float z\n"
                           "property uchar red\n"
                           "element face 2\n"
                           "property list uint8 int32 vertex_index\n"
                           "end_header\n";

} // namespace

TEST_CASE("plyReaderReadsAsciiWithExtraPropertiesAndElements") {
    ImportedMesh m = readPlyText("ply\r\n"
                                 "format ascii 1.0\r\n"
                                 "comment made by hand\r\n"
                                 "element vertex 4\r\n"
                                 "property float x\r\n"
                                 "property float y\r\n"
                                 "property list uchar int stuff\r\n"
                                 "property float z\r\n"
                                 "property uchar red\r\n"
                                 "element face 2\r\n"
                                 "property list uint8 int32 vertex_index\r\n"
                                 "property float quality\r\n"
                                 "element material 1\r\n"
                                 "property list int uchar name\r\n"
                                 "end_header\r\n"
                                 "0 0 0 0 255\r\n"
                                 "1.5 0 2 7 8 0 255\r\n"
                                 "1.5 2.25 1 -3 0 255\r\n"
                                 "0 2.25 0 -0.125 255\r\n"
                                 "4 0 1 2 3 0.5\r\n"
                                 "3 3 2 1 0.25\r\n"
                                 "3 65 66 67\r\n");
    CHECK(m.format == "ply ascii");
    checkKnownMesh(m);
    CHECK(hasNoteContaining(m, "red"));
    CHECK(hasNoteContaining(m, "material"));
}

TEST_CASE("plyReaderReadsOddTypesInBothBinaryByteOrders") {
    auto le = oddBinaryPly(false);
    auto be = oddBinaryPly(true);
    ImportedMesh a = readPly(le, "le.ply");
    ImportedMesh b = readPly(be, "be.ply");
    CHECK(a.format == "ply binary_little_endian");
    CHECK(b.format == "ply binary_big_endian");
    checkKnownMesh(a);
    checkKnownMesh(b);
}

TEST_CASE("plyReaderAcceptsFaceElementBeforeVertexElement") {
    ImportedMesh m = readPlyText("ply\nformat ascii 1.0\n"
                                 "element face 2\nproperty list uchar uint vertex_indices\n"
                                 "element vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                                 "end_header\n"
                                 "4 0 1 2 3\n3 3 2 1\n"
                                 "0 0 0\n1.5 0 0\n1.5 2.25 0\n0 2.25 -0.125\n");
    checkKnownMesh(m);
}

TEST_CASE("plyReaderRejectsVertexCountLargerThanFile") {
    std::string msg = parseErrorMessage(
        [] {
            readPlyText(
                "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000000\nproperty float x\n"
                "property float y\nproperty float z\nend_header\n");
        },
        "t.ply");
    CHECK_MESSAGE(msg.find("line 3") != std::string::npos, msg);
    // Product of count and record size overflows 64 bits.
    parseErrorMessage(
        [] {
            readPlyText("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                        "property float y\nproperty float z\nelement junk 9223372036854775807\n"
                        "property double a\nproperty double b\nend_header\n");
        },
        "t.ply");
    parseErrorMessage([] { readPlyText(std::string(kAsciiHeader) + "0 0 0 0\n"); }, "t.ply");
}

TEST_CASE("plyReaderRejectsNegativeCounts") {
    parseErrorMessage(
        [] { readPlyText("ply\nformat ascii 1.0\nelement vertex -4\nproperty float x\nend_header\n"); },
        "t.ply");
    BinaryBuilder b(false);
    b.text("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list char int vertex_indices\nend_header\n");
    for (int i = 0; i < 9; ++i) b.put(float(i));
    std::size_t faceOffset = b.bytes.size();
    b.put(std::int8_t(-3)).put(0).put(1).put(2);
    std::string msg = parseErrorMessage([&] { readPly(b.bytes, "t.ply"); }, "t.ply");
    CHECK_MESSAGE(msg.find("byte " + std::to_string(faceOffset)) != std::string::npos, msg);
}

TEST_CASE("plyReaderRejectsOutOfRangeIndices") {
    std::string ascii = parseErrorMessage(
        [] {
            readPlyText(std::string(kAsciiHeader) + "0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n3 0 1 4\n3 0 1 2\n");
        },
        "t.ply");
    CHECK_MESSAGE(ascii.find("line 16") != std::string::npos, ascii);
    BinaryBuilder b(true);
    b.text("ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n");
    for (int i = 0; i < 9; ++i) b.put(float(i));
    b.put(std::uint8_t(3)).put(0).put(-1).put(2);
    parseErrorMessage([&] { readPly(b.bytes, "t.ply"); }, "t.ply");
}

TEST_CASE("plyReaderRejectsListRunningPastEndOfFile") {
    BinaryBuilder b(false);
    b.text("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n");
    for (int i = 0; i < 9; ++i) b.put(float(i));
    b.put(std::uint32_t(0xffffffffu)).put(0).put(1).put(2);
    parseErrorMessage([&] { readPly(b.bytes, "t.ply"); }, "t.ply");
}

TEST_CASE("plyReaderRejectsBadHeaders") {
    parseErrorMessage([] { readPlyText("plx\nformat ascii 1.0\nend_header\n"); }, "t.ply");
    parseErrorMessage([] { readPlyText("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"); },
                      "t.ply");
    parseErrorMessage(
        [] { readPlyText("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n0\n"); },
        "t.ply");
    parseErrorMessage(
        [] {
            readPlyText(
                "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                "property float z\nelement face 0\nproperty list float int vertex_indices\nend_header\n");
        },
        "t.ply");
    parseErrorMessage(
        [] { readPlyText("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n"); },
        "t.ply");
}

TEST_CASE("plyReaderReadsSharedBunnyAsciiAndHorseBinary") {
    // Counts from ../shared/meshes/README.md.
    for (StoredCounts c : {StoredCounts{"bunny.ply", 35947, 69451, "ply ascii"},
                           StoredCounts{"horse.ply", 48485, 96966, "ply binary_little_endian"}}) {
        std::string path = requireSharedMesh(c.file);
        if (path.empty()) return;
        checkStoredCounts(path, c, readMeshFile);
    }
}
