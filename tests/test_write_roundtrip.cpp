#include "convert/MeshIO.h"
#include "convert/MeshWriters.h"
#include "support/ReaderTestUtil.h"
#include "support/Shapes.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>

using namespace mrmesh;
using namespace mrmesh::test;

namespace {

// Coordinates that need all 17 significant digits, far from the origin, tiny, negative zero
// and subnormal, so an inexact writer or parser would be caught.
TriangleMesh awkwardMesh() {
    TriangleMesh m = torus(12, 8);
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> jitter(-1, 1);
    for (Vec3& p : m.positions)
        p = Vec3{p.x * std::numbers::pi + jitter(rng) * 1e-9, p.y * 1e7 + jitter(rng),
                 p.z / 3.0 + jitter(rng) * 1e-300};
    m.positions[0] = {-0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()};
    m.positions[1] = {std::numeric_limits<double>::lowest(), 1e-310, 0.1};
    return m;
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

void checkExactlyEqual(const TriangleMesh& a, const TriangleMesh& b) {
    REQUIRE(a.positions.size() == b.positions.size());
    for (std::size_t i = 0; i < a.positions.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            CAPTURE(i);
            CHECK(sameBits(a.positions[i][k], b.positions[i][k]));
        }
    CHECK(a.triangles == b.triangles);
}

std::filesystem::path tempDir() {
    std::filesystem::path d = std::filesystem::temp_directory_path() /
                              ("mrmesh_roundtrip_" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(d);
    return d;
}

} // namespace

TEST_CASE("writersRoundTripPositionsBitExactlyThroughFiles") {
    TriangleMesh mesh = awkwardMesh();
    std::filesystem::path dir = tempDir();
    for (const char* ext : {".obj", ".ply", ".off"}) {
        CAPTURE(ext);
        std::string path = (dir / (std::string("mesh") + ext)).string();
        writeMeshFile(path, mesh);
        ImportedMesh back = readMeshFile(path);
        checkExactlyEqual(mesh, back.mesh);
        CHECK(back.verticesRead == mesh.positions.size());
        CHECK(back.facesRead == mesh.triangles.size());
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("writersRoundTripEmptyMeshes") {
    TriangleMesh empty;
    auto obj = encodeObj(empty);
    auto ply = encodePly(empty);
    auto off = encodeOff(empty);
    CHECK(readObj(obj, "e.obj").mesh.positions.empty());
    CHECK(readPly(ply, "e.ply").mesh.positions.empty());
    CHECK(readOff(off, "e.off").mesh.positions.empty());
}

TEST_CASE("plyWriterWritesBinaryLittleEndianWithDoubleCoordinates") {
    auto bytes = encodePly(tetrahedron());
    std::string text(bytes.begin(), bytes.end());
    CHECK(text.find("format binary_little_endian 1.0\n") != std::string::npos);
    CHECK(text.find("property double x\n") != std::string::npos);
    CHECK(text.find("property list uchar uint vertex_indices\n") != std::string::npos);
    ImportedMesh m = readPly(bytes, "t.ply");
    CHECK(m.format == "ply binary_little_endian");
    checkExactlyEqual(tetrahedron(), m.mesh);
}

TEST_CASE("writeMeshFileRejectsUnwritableFormatsAndPaths") {
    std::filesystem::path dir = tempDir();
    auto kindOf = [](auto call) {
        try {
            call();
        } catch (const Error& e) {
            return e.kind();
        }
        FAIL("no mrmesh::Error thrown");
        return ErrorKind::Mesh;
    };
    CHECK(kindOf([&] { writeMeshFile((dir / "m.stl").string(), cube()); }) == ErrorKind::Usage);
    CHECK(kindOf([&] { writeMeshFile((dir / "m.xyz").string(), cube()); }) == ErrorKind::Usage);
    CHECK(kindOf([&] { writeMeshFile((dir / "missing" / "m.obj").string(), cube()); }) == ErrorKind::Io);
    CHECK(kindOf([&] { readMeshFile((dir / "absent.ply").string()); }) == ErrorKind::Io);
    CHECK(kindOf([&] { readMeshFile((dir / "m.unknown").string()); }) == ErrorKind::Usage);
    std::filesystem::create_directories(dir / "adir.obj");
    CHECK(kindOf([&] { readMeshFile((dir / "adir.obj").string()); }) == ErrorKind::Io);
    std::filesystem::remove_all(dir);
}

TEST_CASE("readMeshFileRefusesFilesLargerThanTheLimitBeforeReading") {
    std::filesystem::path dir = tempDir();
    std::filesystem::path big = dir / "big.stl";
    { std::ofstream(big.string()) << "solid"; }
    std::error_code ec;
    // Sparse: no disk space is used, and the reader must refuse without reading it.
    std::filesystem::resize_file(big, kMaxMeshFileBytes + 1, ec);
    if (ec) {
        MESSAGE("MRMESH_SKIPPED: cannot create a sparse file here: " << ec.message());
        std::filesystem::remove_all(dir);
        return;
    }
    try {
        readMeshFile(big.string());
        FAIL("a file over the limit was read");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Io);
        CHECK(std::string(e.what()).find("limit") != std::string::npos);
    }
    std::filesystem::remove_all(dir);
}
