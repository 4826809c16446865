#include "convert/MeshIO.h"
#include "mesh/Clean.h"
#include "mesh/Topology.h"
#include "support/ReaderTestUtil.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <initializer_list>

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

// The octahedron with vertices on the axes (+x -x +y -y +z -z), stored as two triangle
// strips with -1 restarts: the first record holds a run of 3 triangles then one of 4, so a
// winding parity carried over the restart would flip the second run; the second record holds
// leading, doubled and trailing restarts, a run of 1 triangle and a run of 2 vertices that
// makes none.
const std::vector<Vec3> kOctahedron = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
const std::vector<std::vector<std::int64_t>> kOctahedronStrips = {{0, 2, 4, 1, 3, -1, 1, 2, 5, 0, 3, 4},
                                                                  {-1, 3, 1, 5, -1, -1, 4, 3, -1}};
// Every one facing outward.
const std::vector<Triangle> kOctahedronTriangles = {{0, 2, 4}, {4, 2, 1}, {4, 1, 3}, {1, 2, 5},
                                                    {5, 2, 0}, {5, 0, 3}, {3, 0, 4}, {3, 1, 5}};

std::string octahedronAsciiVertices() {
    std::string s;
    for (const Vec3& p : kOctahedron)
        s +=
            std::to_string(int(p.x)) + " " + std::to_string(int(p.y)) + " " + std::to_string(int(p.z)) + "\n";
    return s;
}

std::string asciiStripList(const std::vector<std::int64_t>& strip) {
    std::string s = std::to_string(strip.size());
    for (std::int64_t v : strip) s += " " + std::to_string(v);
    return s + "\n";
}

std::string asciiOctahedronStrips() {
    return "ply\nformat ascii 1.0\ncomment strips as Stanford's tools wrote them\nelement vertex 6\n"
           "property float x\nproperty float y\nproperty float z\nelement tristrips 2\n"
           "property list int int vertex_indices\nend_header\n" +
           octahedronAsciiVertices() + asciiStripList(kOctahedronStrips[0]) +
           asciiStripList(kOctahedronStrips[1]);
}

// Little endian with uchar counts and int indices; big endian with short counts and uint
// indices, whose restart -1 is stored as 0xffffffff.
std::vector<std::uint8_t> binaryOctahedronStrips(bool bigEndian) {
    BinaryBuilder b(bigEndian);
    b.text(std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
           " 1.0\nelement vertex 6\nproperty double x\nproperty double y\nproperty double z\n"
           "element tristrips 2\n" +
           (bigEndian ? "property list int16 uint32 vertex_indices\n"
                      : "property list uchar int vertex_indices\n") +
           "end_header\n");
    for (const Vec3& p : kOctahedron) b.put(double(p.x)).put(double(p.y)).put(double(p.z));
    for (const std::vector<std::int64_t>& strip : kOctahedronStrips) {
        if (bigEndian)
            b.put(std::int16_t(strip.size()));
        else
            b.put(std::uint8_t(strip.size()));
        for (std::int64_t v : strip)
            if (bigEndian)
                b.put(std::uint32_t(v));
            else
                b.put(std::int32_t(v));
    }
    return b.bytes;
}

// The strips' triangles as read, then cleaned: one closed, manifold, orientable surface whose
// faces already agreed with each other and faced outward.
void checkOctahedronFromStrips(const ImportedMesh& m) {
    CHECK(m.verticesRead == 6);
    CHECK(m.facesRead == 8);
    CHECK(m.mesh.positions == kOctahedron);
    CHECK(m.mesh.triangles == kOctahedronTriangles);
    CHECK(hasNoteContaining(m, "3 triangle strips (tristrips) read as 8 triangles"));
    CHECK(hasNoteContaining(m, "1 strip runs of fewer than 3 vertices ignored"));
    CHECK(m.warnings.empty());
    CHECK(analyzeTopology(m.mesh).misorientedEdges == 0);
    CleanReport report;
    TriangleMesh cleaned = cleanMesh(m.mesh, CleanOptions{}, report);
    CHECK(report.refusal.empty());
    CHECK(report.flippedFaces == 0);
    CHECK(report.invertedComponents == 0);
    CHECK(cleaned.triangles.size() == 8);
    MeshTopology topo = analyzeTopology(cleaned);
    CHECK(topo.manifold());
    CHECK(topo.orientable);
    CHECK(topo.boundaryLoops == 0);
    CHECK(topo.eulerCharacteristic == 2);
}

} // namespace

TEST_CASE("plyReaderReadsTristripsWithRestartsAsTriangles") {
    SUBCASE("ascii") {
        ImportedMesh m = readPlyText(asciiOctahedronStrips());
        CHECK(m.format == "ply ascii");
        checkOctahedronFromStrips(m);
    }
    SUBCASE("binary little endian") {
        auto bytes = binaryOctahedronStrips(false);
        ImportedMesh m = readPly(bytes, "le.ply");
        CHECK(m.format == "ply binary_little_endian");
        checkOctahedronFromStrips(m);
    }
    SUBCASE("binary big endian") {
        auto bytes = binaryOctahedronStrips(true);
        ImportedMesh m = readPly(bytes, "be.ply");
        CHECK(m.format == "ply binary_big_endian");
        checkOctahedronFromStrips(m);
    }
}

TEST_CASE("plyReaderKeepsTheDegenerateTrianglesOfAStripForCleaning") {
    // A repeated index turns a strip around; its zero-area triangles are the cleaning's to drop.
    ImportedMesh m =
        readPlyText("ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                    "property float z\nelement tristrips 1\nproperty list uchar uint vertex_indices\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 1 0\n"
                    "6 0 1 2 3 3 4\n");
    CHECK(m.facesRead == 4);
    CHECK(m.mesh.triangles == std::vector<Triangle>{{0, 1, 2}, {2, 1, 3}, {2, 3, 3}, {3, 3, 4}});
    CleanReport report;
    TriangleMesh cleaned = cleanMesh(m.mesh, CleanOptions{}, report);
    CHECK(report.degenerateFaces == 2);
    CHECK(cleaned.triangles.size() == 2);
}

TEST_CASE("plyReaderTakesMinusOneAndTheUnsignedMaximumAsStripRestarts") {
    // In an unsigned index type a written -1 is the type's largest value; ascii may hold either.
    ImportedMesh m =
        readPlyText("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                    "property float z\nelement tristrips 1\nproperty list uchar uint16 vertex_indices\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                    "11 0 1 2 -1 1 3 2 65535 2 1 0\n");
    CHECK(m.mesh.triangles == std::vector<Triangle>{{0, 1, 2}, {1, 3, 2}, {2, 1, 0}});
    BinaryBuilder b(false);
    b.text("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nelement tristrips 1\nproperty list uchar uchar vertex_indices\nend_header\n");
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b.put(v);
    b.put(std::uint8_t(7));
    for (std::uint8_t v : {0, 1, 2, 255, 2, 1, 0}) b.put(v);
    CHECK(readPly(b.bytes, "t.ply").mesh.triangles == std::vector<Triangle>{{0, 1, 2}, {2, 1, 0}});
}

TEST_CASE("plyReaderTakesBothFaceAndTristripsElements") {
    // Strips before faces in the file: the triangles come in file order.
    ImportedMesh m =
        readPlyText("ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
                    "property float z\nelement tristrips 1\nproperty list uchar int vertex_index\n"
                    "element face 2\nproperty list uchar int vertex_indices\nend_header\n" +
                    octahedronAsciiVertices() + "14 4 1 3 -1 1 2 5 0 3 4 -1 3 1 5\n3 0 2 4\n3 2 1 4\n");
    CHECK(m.facesRead == 8);
    CHECK(m.mesh.triangles ==
          std::vector<Triangle>{
              {4, 1, 3}, {1, 2, 5}, {5, 2, 0}, {5, 0, 3}, {3, 0, 4}, {3, 1, 5}, {0, 2, 4}, {2, 1, 4}});
    CHECK(hasNoteContaining(m, "3 triangle strips (tristrips) read as 6 triangles"));
    CHECK_FALSE(hasNoteContaining(m, "fans"));
    CHECK(analyzeTopology(m.mesh).misorientedEdges == 0);
    CleanReport report;
    MeshTopology topo = analyzeTopology(cleanMesh(m.mesh, CleanOptions{}, report));
    CHECK(report.flippedFaces == 0);
    CHECK(topo.manifold());
    CHECK(topo.orientable);
    CHECK(topo.boundaryLoops == 0);
}

TEST_CASE("plyReaderRejectsOutOfRangeStripIndicesWithTheirPosition") {
    const std::string header = "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
                               "property float z\nelement tristrips 2\nproperty list int int vertex_indices\n"
                               "end_header\n";
    // Line 17: the second strip.
    std::string ascii = parseErrorMessage(
        [&] { readPlyText(header + octahedronAsciiVertices() + "4 0 2 4 1\n5 3 1 -1 5 6\n"); }, "t.ply");
    CHECK_MESSAGE(ascii.find("line 17") != std::string::npos, ascii);
    CHECK_MESSAGE(ascii.find("strip index 6 out of range (6 vertices)") != std::string::npos, ascii);
    // Only -1 restarts a signed strip.
    std::string negative = parseErrorMessage(
        [&] { readPlyText(header + octahedronAsciiVertices() + "4 0 2 4 1\n3 3 -2 5\n"); }, "t.ply");
    CHECK_MESSAGE(negative.find("strip index -2") != std::string::npos, negative);

    for (bool bigEndian : {false, true}) {
        CAPTURE(bigEndian);
        BinaryBuilder b(bigEndian);
        b.text(std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
               " 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
               "element tristrips 1\nproperty list uint int16 vertex_indices\nend_header\n");
        for (const Vec3& p : kOctahedron) b.put(float(p.x)).put(float(p.y)).put(float(p.z));
        b.put(std::uint32_t(5)).put(std::int16_t(0)).put(std::int16_t(2)).put(std::int16_t(-1));
        const std::size_t badOffset = b.bytes.size();
        b.put(std::int16_t(7)).put(std::int16_t(1));
        std::string msg = parseErrorMessage([&] { readPly(b.bytes, "t.ply"); }, "t.ply");
        CHECK_MESSAGE(msg.find("byte " + std::to_string(badOffset)) != std::string::npos, msg);
        CHECK_MESSAGE(msg.find("strip index 7 out of range (6 vertices) in strip 0") != std::string::npos,
                      msg);
    }
}

TEST_CASE("plyReaderRefusesTristripsWithoutIndicesOrWithFloatIndices") {
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement tristrips 1\n";
    std::string missing = parseErrorMessage(
        [&] {
            readPlyText(head + "property list int int corners\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
        },
        "t.ply");
    CHECK_MESSAGE(missing.find("tristrips element has no vertex_indices") != std::string::npos, missing);
    parseErrorMessage(
        [&] {
            readPlyText(head +
                        "property list int float vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
        },
        "t.ply");
}

TEST_CASE("plyReaderSkipsANonKeywordHeaderLineWithAWarning") {
    // As Blender 2.4's exporter wrote its signature: without "comment".
    ImportedMesh m =
        readPlyText("ply\nformat ascii 1.0\n"
                    "Created by Blender 2.47 - www.blender.org, source file: 'cube.blend'\n"
                    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                    "property uchar red\nelement face 2\nproperty list uint8 int32 vertex_index\n"
                    "end_header\n"
                    "0 0 0 1\n1.5 0 0 1\n1.5 2.25 0 1\n0 2.25 -0.125 1\n4 0 1 2 3\n3 3 2 1\n");
    checkKnownMesh(m);
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0] ==
          "t.ply: line 3: header line 'Created by Blender 2.47 - www.blender.org, source file: "
          "'cube.blend'' is not a PLY keyword; skipped");
}

TEST_CASE("plyReaderStillRefusesBrokenHeadersAroundSkippedLines") {
    const std::string junk = "Created by Blender 247\n";
    // No "ply" magic: the non-keyword line does not make up for it.
    parseErrorMessage([&] { readPlyText(junk + "format ascii 1.0\nelement vertex 0\nend_header\n"); },
                      "t.ply");
    // No format line.
    std::string noFormat = parseErrorMessage(
        [&] {
            readPlyText("ply\n" + junk +
                        "element vertex 1\nproperty float x\nproperty float y\nproperty float "
                        "z\nend_header\n0 0 0\n");
        },
        "t.ply");
    CHECK_MESSAGE(noFormat.find("no format line") != std::string::npos, noFormat);
    // No end_header.
    std::string noEnd = parseErrorMessage(
        [&] { readPlyText("ply\nformat ascii 1.0\n" + junk + "element vertex 0\nproperty float x\n"); },
        "t.ply");
    CHECK_MESSAGE(noEnd.find("no end_header") != std::string::npos, noEnd);
    // A bad property type.
    std::string badType = parseErrorMessage(
        [&] {
            readPlyText("ply\nformat ascii 1.0\n" + junk +
                        "element vertex 1\nproperty quad x\nend_header\n0\n");
        },
        "t.ply");
    CHECK_MESSAGE(badType.find("line 5") != std::string::npos, badType);
}

TEST_CASE("plyReaderCapsTheWarningsOfManySkippedHeaderLines") {
    const std::string magicAndFormat = "ply\nformat ascii 1.0\n";
    std::string header = magicAndFormat;
    for (int i = 0; i < 20; ++i) header += "junk line " + std::to_string(i) + "\n";
    header += std::string(kAsciiHeader).substr(magicAndFormat.size());
    ImportedMesh m = readPlyText(header + std::string("0 0 0 1\n1.5 0 0 1\n1.5 2.25 0 1\n"
                                                      "0 2.25 -0.125 1\n4 0 1 2 3\n3 3 2 1\n"));
    checkKnownMesh(m);
    REQUIRE(m.warnings.size() == 9);
    CHECK(m.warnings[7].find("line 10: header line 'junk line 7'") != std::string::npos);
    CHECK(m.warnings[8] == "t.ply: 12 more header lines that are not PLY keywords skipped");
}

TEST_CASE("plyReaderSaysAFileWithoutFaceOrTristripsHoldsNoTriangles") {
    try {
        readPlyText(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
            "0 0 0\n1 0 0\n0 1 0\n0 1\n");
        FAIL("a PLY without faces must be refused");
    } catch (const Error& e) {
        // As for an OBJ without faces (`check` exits 1): the file is fine but holds no surface.
        CHECK(e.kind() == ErrorKind::Mesh);
        CHECK(e.exitCode() == 1);
        CHECK(std::string(e.what()) == "t.ply: has no face or tristrips element (3 points and no triangles)");
    }
}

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
