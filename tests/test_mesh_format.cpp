#include "convert/MeshIO.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

using namespace mrmesh;

TEST_CASE("meshFormatFromPathIgnoresCaseAndDirectories") {
    CHECK(meshFormatFromPath("a/b/bunny.PLY") == MeshFileFormat::Ply);
    CHECK(meshFormatFromPath("x.glb") == MeshFileFormat::Glb);
    CHECK(meshFormatFromPath("dir.obj/file") == MeshFileFormat::Unknown);
    CHECK(meshFormatFromPath("noext") == MeshFileFormat::Unknown);
    CHECK(canWriteMeshFormat(MeshFileFormat::Off));
    CHECK_FALSE(canWriteMeshFormat(MeshFileFormat::Stl));
}

TEST_CASE("surfaceBoundingBoxSkipsUnreferencedVertices") {
    TriangleMesh m = test::cube();
    m.positions.push_back({100, 100, 100});
    BoundingBox box = surfaceBoundingBox(m);
    CHECK(box.max == Vec3{1, 1, 1});
    CHECK(box.diagonal() == doctest::Approx(std::sqrt(3.0)));
}
