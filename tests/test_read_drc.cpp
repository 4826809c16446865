#include "GltfTestSupport.h"
#include "convert/MeshIO.h"
#include "mesh/Error.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <optional>

using namespace mrmesh;

namespace {

std::optional<ImportedMesh> readSharedDrc(const std::string& name) {
    std::string path = test::requireSharedMesh(name);
    if (path.empty()) return std::nullopt;
    std::vector<std::uint8_t> bytes = test::fileBytes(path);
    REQUIRE_FALSE(bytes.empty());
    return readDrc(bytes, path);
}

void checkConsistent(const ImportedMesh& m) {
    CHECK(m.format == "drc");
    CHECK(m.verticesRead == m.mesh.positions.size());
    CHECK(m.facesRead == m.mesh.triangles.size());
    for (const Triangle& t : m.mesh.triangles)
        for (VertexId v : t) REQUIRE(v < m.mesh.positions.size());
    for (const Vec3& p : m.mesh.positions) REQUIRE(isFinite(p));
}

// draco_test_nm.obj, the source of the drc_test_nm files, has 170 faces (README).
constexpr std::uint64_t kTestNmFaces = 170;

} // namespace

TEST_CASE("drcReaderDecodesEdgebreakerBunny") {
    auto m = readSharedDrc("drc_bunny_gltf.drc");
    if (!m) return;
    checkConsistent(*m);
    CHECK(m->facesRead == 69451);
    CHECK(m->verticesRead == 34834);
}

TEST_CASE("drcReaderDecodesSequentialCar") {
    auto m = readSharedDrc("drc_car.drc");
    if (!m) return;
    checkConsistent(*m);
    CHECK(m->facesRead == 1744);
    CHECK(m->verticesRead == 1856);
}

TEST_CASE("drcReaderDecodesCubeInEveryEncoding") {
    auto reference = readSharedDrc("drc_cube_att.drc");
    if (!reference) return;
    checkConsistent(*reference);
    CHECK(reference->verticesRead == 24);
    CHECK(reference->facesRead == 12);
    const BoundingBox box = surfaceBoundingBox(reference->mesh);
    for (const char* name :
         {"drc_cube_att.obj.edgebreaker.cl10.2.2.drc", "drc_cube_att.obj.sequential.cl3.2.2.drc"}) {
        CAPTURE(name);
        auto m = readSharedDrc(name);
        if (!m) return;
        checkConsistent(*m);
        CHECK(m->facesRead == reference->facesRead);
        const BoundingBox other = surfaceBoundingBox(m->mesh);
        CHECK(distance(other.min, box.min) < 0.01 * box.diagonal());
        CHECK(distance(other.max, box.max) < 0.01 * box.diagonal());
    }
}

TEST_CASE("drcReaderDecodesOldAndNewBitstreamsAlike") {
    for (const char* name : {"drc_test_nm.obj.edgebreaker.0.9.1.drc", "drc_test_nm.obj.sequential.0.9.1.drc",
                             "drc_test_nm.obj.edgebreaker.cl10.2.2.drc"}) {
        CAPTURE(name);
        auto m = readSharedDrc(name);
        if (!m) return;
        checkConsistent(*m);
        CHECK(m->facesRead == kTestNmFaces);
    }
}

TEST_CASE("drcReaderRefusesPointCloud") {
    std::string path = test::requireSharedMesh("drc_point_cloud_no_qp.drc");
    if (path.empty()) return;
    std::vector<std::uint8_t> bytes = test::fileBytes(path);
    try {
        readDrc(bytes, path);
        FAIL("a point cloud must be refused");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Mesh); // read, but no triangles: as a PLY of points only
        CHECK(std::string(e.what()).find("point cloud") != std::string::npos);
        CHECK(std::string(e.what()).find(path) != std::string::npos);
    }
}

TEST_CASE("drcReaderRefusesNonDracoBytes") {
    for (const std::string& junk :
         {std::string(), std::string("DRACO"), std::string("not a draco file at all")}) {
        CAPTURE(junk);
        try {
            readDrc(test::stringBytes(junk), "junk.drc");
            FAIL("junk must be refused");
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::Parse);
        }
    }
}
