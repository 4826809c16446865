#include "convert/MeshIO.h"
#include "support/ReaderTestUtil.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

using namespace mrmesh;
using namespace mrmesh::test;

namespace {

ImportedMesh readOffText(const std::string& text) {
    auto bytes = bytesOf(text);
    return readOff(bytes, "t.off");
}

// Geomview's binary layout: big-endian, a colour count (and colours) after each face.
std::vector<std::uint8_t> geomviewBinaryOff() {
    BinaryBuilder b(true);
    b.text("OFF BINARY\n").put(std::int32_t(4)).put(std::int32_t(2)).put(std::int32_t(0));
    for (const Vec3& p : kKnownPositions) b.put(float(p.x)).put(float(p.y)).put(float(p.z));
    b.put(4).put(0).put(1).put(2).put(3).put(0);
    b.put(3).put(3).put(2).put(1).put(3).put(1.0f).put(0.5f).put(0.0f);
    return b.bytes;
}

// pmp-library's layout (like amo.off): little-endian, no colour count.
std::vector<std::uint8_t> pmpBinaryOff() {
    BinaryBuilder b(false);
    b.text("OFF BINARY\n").put(std::int32_t(4)).put(std::int32_t(2)).put(std::int32_t(0));
    for (const Vec3& p : kKnownPositions) b.put(float(p.x)).put(float(p.y)).put(float(p.z));
    b.put(4).put(0).put(1).put(2).put(3);
    b.put(3).put(3).put(2).put(1);
    return b.bytes;
}

} // namespace

TEST_CASE("offReaderReadsAsciiWithCommentsPolygonsAndFaceColours") {
    ImportedMesh m = readOffText("OFF\n"
                                 "# a comment line\n"
                                 "4 2 0 # counts\n"
                                 "\n"
                                 "0 0 0\n1.5 0 0\n1.5 2.25 0   # a vertex comment\n0 2.25 -0.125\n"
                                 "4 0 1 2 3 255 0 0\n"
                                 "3 3 2 1 0.5 0.5 0.5 1\n");
    CHECK(m.format == "off");
    checkKnownMesh(m);
    CHECK(hasNoteContaining(m, "fan"));
}

TEST_CASE("offReaderIgnoresPerVertexDataOfPrefixedVariants") {
    ImportedMesh c =
        readOffText("COFF\n4 2 0\n0 0 0 255 0 0 255\n1.5 0 0 0 255 0 255\n1.5 2.25 0 0 0 255 255\n"
                    "0 2.25 -0.125 1 1 1 1\n4 0 1 2 3\n3 3 2 1\n");
    checkKnownMesh(c);
    ImportedMesh n =
        readOffText("NOFF 4 2 6\n0 0 0 0 0 1\n1.5 0 0 0 0 1\n1.5 2.25 0 0 0 1\n0 2.25 -0.125 0 0 1\n"
                    "4 0 1 2 3\n3 3 2 1\n");
    checkKnownMesh(n);
    ImportedMesh st =
        readOffText("STnOFF 3\n4 2 0\n0 0 0 0 0\n1.5 0 0 1 0\n1.5 2.25 0 1 1\n0 2.25 -0.125 0 1\n"
                    "4 0 1 2 3\n3 3 2 1\n");
    checkKnownMesh(st);
}

TEST_CASE("offReaderReadsBothBinaryLayouts") {
    auto geomview = geomviewBinaryOff();
    auto pmp = pmpBinaryOff();
    ImportedMesh a = readOff(geomview, "g.off");
    ImportedMesh b = readOff(pmp, "p.off");
    CHECK(a.format == "off binary");
    CHECK(b.format == "off binary");
    checkKnownMesh(a);
    checkKnownMesh(b);
}

TEST_CASE("offReaderRejectsCountsLargerThanFile") {
    std::string msg = parseErrorMessage([] { readOffText("OFF\n# c\n100000000 1 0\n0 0 0\n"); }, "t.off");
    CHECK_MESSAGE(msg.find("line 3") != std::string::npos, msg);
    parseErrorMessage([] { readOffText("OFF\n3 -1 0\n0 0 0\n0 0 0\n0 0 0\n"); }, "t.off");
    parseErrorMessage([] { readOffText("OFF\n3 99999999999999999999 0\n0 0 0\n0 0 0\n0 0 0\n"); }, "t.off");
    BinaryBuilder b(true);
    b.text("OFF BINARY\n").put(std::int32_t(0x7fffffff)).put(std::int32_t(0x7fffffff)).put(0);
    b.put(0.0f).put(0.0f).put(0.0f);
    std::string bin = parseErrorMessage([&] { readOff(b.bytes, "t.off"); }, "t.off");
    CHECK_MESSAGE(bin.find("byte 11") != std::string::npos, bin);
}

TEST_CASE("offReaderRejectsBadFacesWithLineOrByte") {
    std::string range =
        parseErrorMessage([] { readOffText("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"); }, "t.off");
    CHECK_MESSAGE(range.find("line 6") != std::string::npos, range);
    parseErrorMessage([] { readOffText("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n"); }, "t.off");
    parseErrorMessage([] { readOffText("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n"); }, "t.off");
    auto truncated = pmpBinaryOff();
    truncated.resize(truncated.size() - 2);
    parseErrorMessage([&] { readOff(truncated, "t.off"); }, "t.off");
    auto badIndex = geomviewBinaryOff();
    badIndex[11 + 12 + 48 + 4 + 3] = 9; // first index of the first face becomes 9
    parseErrorMessage([&] { readOff(badIndex, "t.off"); }, "t.off");
}

TEST_CASE("offReaderRejectsNonOffFiles") {
    parseErrorMessage([] { readOffText("PLY\n3 1 0\n"); }, "t.off");
    parseErrorMessage([] { readOffText(""); }, "t.off");
    parseErrorMessage([] { readOffText("4OFF\n1 0 0\n0 0 0 1\n"); }, "t.off");
}

TEST_CASE("offReaderReadsSharedBinaryAmoAndAsciiFertility") {
    // Counts from ../shared/meshes/README.md.
    for (StoredCounts c : {StoredCounts{"amo.off", 90112, 180220, "off binary"},
                           StoredCounts{"fertility.off", 4494, 9000, "off"}}) {
        std::string path = requireSharedMesh(c.file);
        if (path.empty()) return;
        checkStoredCounts(path, c, readMeshFile);
    }
}
