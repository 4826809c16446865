#include "convert/MeshIO.h"
#include "support/ReaderTestUtil.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace mrmesh;
using namespace mrmesh::test;

namespace {

ImportedMesh readObjText(const std::string& text) {
    auto bytes = bytesOf(text);
    return readObj(bytes, "t.obj");
}

} // namespace

TEST_CASE("objReaderFanTriangulatesQuadsAndCountsPolygonsOnce") {
    ImportedMesh m = readObjText("# a square and a triangle\n"
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
                                 "f 1 2 3 4\n"
                                 "f 1 2 5\n");
    CHECK(m.format == "obj");
    CHECK(m.verticesRead == 5);
    CHECK(m.facesRead == 2);
    REQUIRE(m.mesh.triangles.size() == 3);
    CHECK(m.mesh.triangles[0] == Triangle{0, 1, 2});
    CHECK(m.mesh.triangles[1] == Triangle{0, 2, 3});
    CHECK(m.mesh.triangles[2] == Triangle{0, 1, 4});
    CHECK(m.mesh.positions[4] == Vec3{0.5, 0.5, 1});
}

TEST_CASE("objReaderResolvesNegativeIndicesAgainstVerticesSoFar") {
    ImportedMesh m = readObjText("v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                 "f -3 -2 -1\n"
                                 "v 0 0 1\n"
                                 "f -4 -1 -3\n");
    REQUIRE(m.mesh.triangles.size() == 2);
    CHECK(m.mesh.triangles[0] == Triangle{0, 1, 2});
    CHECK(m.mesh.triangles[1] == Triangle{0, 3, 1});
}

TEST_CASE("objReaderIgnoresNormalsTexcoordsAndMaterialsWithNotes") {
    ImportedMesh m = readObjText("mtllib does_not_exist.mtl\n"
                                 "o thing\n"
                                 "v 0 0 0 1\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 0 1\n"
                                 "vn 0 0 1\n"
                                 "usemtl red\n"
                                 "s off\n"
                                 "f 1/1/1 2/2/1 3/3/1 # comment after a face\n"
                                 "f 1//1 2//1 3//1\n"
                                 "f 1/1 2/2 3/3\n");
    CHECK(m.facesRead == 3);
    CHECK(m.mesh.triangles.size() == 3);
    for (const Triangle& t : m.mesh.triangles) CHECK(t == Triangle{0, 1, 2});
    CHECK(m.mesh.positions[1] == Vec3{1, 0, 0});
    CHECK(hasNoteContaining(m, "normals"));
    CHECK(hasNoteContaining(m, "texture"));
    CHECK(hasNoteContaining(m, "material"));
}

TEST_CASE("objReaderAcceptsCrlfAndPlusSignsAndNanText") {
    ImportedMesh m = readObjText("v +1 -2 3e2\r\nv nan inf 0\r\nv 0 0 0\r\nf 1 2 3\r\n");
    CHECK(m.mesh.positions[0] == Vec3{1, -2, 300});
    CHECK(std::isnan(m.mesh.positions[1].x));
    CHECK(std::isinf(m.mesh.positions[1].y));
    CHECK(m.mesh.triangles.size() == 1);
}

TEST_CASE("objReaderAllowsForwardReferencesToLaterVertices") {
    ImportedMesh m = readObjText("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
    CHECK(m.mesh.triangles.size() == 1);
    CHECK(indicesInRange(m));
}

TEST_CASE("objReaderRejectsOutOfRangeIndexWithItsLine") {
    std::string msg =
        parseErrorMessage([] { readObjText("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n"); }, "t.obj");
    CHECK_MESSAGE(msg.find("line 5") != std::string::npos, msg);
}

TEST_CASE("objReaderRejectsZeroAndTooNegativeIndices") {
    std::string zero =
        parseErrorMessage([] { readObjText("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"); }, "t.obj");
    CHECK(zero.find("line 4") != std::string::npos);
    std::string neg =
        parseErrorMessage([] { readObjText("v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n"); }, "t.obj");
    CHECK(neg.find("line 3") != std::string::npos);
    parseErrorMessage([] { readObjText("v 0 0 0\nf 1 1 99999999999999999999999\n"); }, "t.obj");
}

TEST_CASE("objReaderRejectsMalformedVertices") {
    std::string shortV = parseErrorMessage([] { readObjText("v 0 0 0\nv 1 0\n"); }, "t.obj");
    CHECK(shortV.find("line 2") != std::string::npos);
    std::string garbage = parseErrorMessage([] { readObjText("v 0 0 0\n\n\nv 1 0 zz\n"); }, "t.obj");
    CHECK(garbage.find("line 4") != std::string::npos);
    parseErrorMessage([] { readObjText("v 1e999 0 0\n"); }, "t.obj");
    parseErrorMessage([] { readObjText("v 0 0 0\nf 1 x 1\n"); }, "t.obj");
}

TEST_CASE("objReaderReadsSharedCatHead") {
    std::string path = requireSharedMesh("cat_head.obj");
    if (path.empty()) return;
    ImportedMesh m = readMeshFile(path);
    CHECK(m.verticesRead == 131);
    CHECK(m.facesRead == 248);
    CHECK(m.mesh.triangles.size() == 248);
    CHECK(indicesInRange(m));
}

TEST_CASE("objReaderReadsSharedSuzanneWithPolygons") {
    std::string path = requireSharedMesh("suzanne.obj");
    if (path.empty()) return;
    ImportedMesh m = readMeshFile(path);
    CHECK(m.verticesRead == 507);
    CHECK(m.facesRead == 500);
    CHECK(m.mesh.triangles.size() == 968);
    CHECK(indicesInRange(m));
    CHECK(hasNoteContaining(m, "fan"));
}
