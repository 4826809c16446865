#include "GltfTestSupport.h"
#include "convert/MeshIO.h"
#include "mesh/Error.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

using namespace mrmesh;
using mrmesh::test::GltfBuilder;

namespace {

std::optional<ImportedMesh> readShared(const std::string& relative) {
    std::string path = test::requireSharedMesh(relative);
    if (path.empty()) return std::nullopt;
    std::vector<std::uint8_t> bytes = test::fileBytes(path);
    REQUIRE_FALSE(bytes.empty());
    const std::string dir = std::filesystem::path(path).parent_path().string();
    if (relative.ends_with(".glb")) return readGlb(bytes, path, dir);
    return readGltf(bytes, path, dir);
}

bool hasNote(const ImportedMesh& m, const std::string& word) {
    return std::any_of(m.notes.begin(), m.notes.end(),
                       [&](const std::string& n) { return n.find(word) != std::string::npos; });
}

void checkValidIndices(const TriangleMesh& m) {
    for (const Triangle& t : m.triangles)
        for (VertexId v : t) REQUIRE(v < m.positions.size());
}

void checkStoredCounts(const std::string& relative, std::uint64_t vertices, std::uint64_t faces) {
    auto m = readShared(relative);
    if (!m) return;
    CHECK(m->verticesRead == vertices);
    CHECK(m->facesRead == faces);
    CHECK(m->mesh.positions.size() == vertices);
    CHECK(m->mesh.triangles.size() == faces);
    checkValidIndices(m->mesh);
}

void checkSameVector(const Vec3& a, const Vec3& b, double tolerance = 1e-9) {
    CHECK(a.x == doctest::Approx(b.x).epsilon(tolerance));
    CHECK(a.y == doctest::Approx(b.y).epsilon(tolerance));
    CHECK(a.z == doctest::Approx(b.z).epsilon(tolerance));
}

} // namespace

TEST_CASE("glbReaderReadsBoxAsStored") {
    checkStoredCounts("gltf_Box.glb", 24, 12);
    auto m = readShared("gltf_Box.glb");
    if (!m) return;
    CHECK(m->format == "glb");
    // The Khronos box is the closed cube [-0.5, 0.5]^3 with outward faces; its root node
    // only rotates it.
    CHECK(test::signedVolume(m->mesh) == doctest::Approx(1.0));
    CHECK(surfaceBoundingBox(m->mesh).diagonal() == doctest::Approx(std::sqrt(3.0)));
}

TEST_CASE("glbReaderReadsDuckAsStored") {
    checkStoredCounts("gltf_Duck.glb", 2399, 4212);
}

TEST_CASE("gltfReaderReadsAvocadoWithExternalBuffer") {
    checkStoredCounts("gltf_Avocado/Avocado.gltf", 406, 682);
}

TEST_CASE("gltfReaderReadsUnindexedSuzanneAsTriangleSoup") {
    checkStoredCounts("gltf_Suzanne/Suzanne.gltf", 11808, 3936);
    auto m = readShared("gltf_Suzanne/Suzanne.gltf");
    if (!m) return;
    CHECK(m->verticesRead == 3 * m->facesRead);
}

TEST_CASE("glbReaderReadsBlenderMonkey") {
    checkStoredCounts("gltf_monkey_blender.glb", 1966, 968);
}

TEST_CASE("glbReaderIgnoresSkinOfFoxWithNote") {
    checkStoredCounts("gltf_Fox.glb", 1728, 576);
    auto m = readShared("gltf_Fox.glb");
    if (!m) return;
    CHECK(hasNote(*m, "skinning"));
}

TEST_CASE("glbReaderIgnoresEmbeddedTexture") {
    auto textured = readShared("gltf_BoxTextured.glb");
    auto plain = readShared("gltf_Box.glb");
    if (!textured || !plain) return;
    CHECK(hasNote(*textured, "textures"));
    CHECK(textured->facesRead == plain->facesRead);
    CHECK(test::signedVolume(textured->mesh) == doctest::Approx(test::signedVolume(plain->mesh)));
}

TEST_CASE("dracoCompressedGltfMatchesPlainVersion") {
    const std::pair<std::string, std::string> pairs[] = {
        {"gltf_Box.glb", "gltf_Box_draco/Box.gltf"},
        {"gltf_Duck.glb", "gltf_Duck_draco/Duck.gltf"},
        {"gltf_Avocado/Avocado.gltf", "gltf_Avocado_draco/Avocado.gltf"},
    };
    for (const auto& [plainName, dracoName] : pairs) {
        CAPTURE(dracoName);
        auto plain = readShared(plainName);
        auto draco = readShared(dracoName);
        if (!plain || !draco) return;
        CHECK(hasNote(*draco, "KHR_draco_mesh_compression"));
        CHECK(draco->facesRead == plain->facesRead);
        CHECK(draco->mesh.triangles.size() == plain->mesh.triangles.size());
        checkValidIndices(draco->mesh);
        // Draco quantizes positions, so the boxes agree only to a small part of the size.
        BoundingBox a = surfaceBoundingBox(plain->mesh), b = surfaceBoundingBox(draco->mesh);
        const double tolerance = 0.01 * a.diagonal();
        CHECK(a.diagonal() > 0);
        CHECK(distance(a.min, b.min) < tolerance);
        CHECK(distance(a.max, b.max) < tolerance);
    }
}

TEST_CASE("gltfReaderReportsMissingExternalBufferAsError") {
    std::string path = test::requireSharedMesh("gltf_Avocado/Avocado.gltf");
    if (path.empty()) return;
    std::vector<std::uint8_t> bytes = test::fileBytes(path);
    // The right file, but looked for beside a directory that lacks its .bin.
    const std::string elsewhere = std::filesystem::temp_directory_path().string();
    try {
        readGltf(bytes, path, elsewhere + "/mrmesh-no-such-dir");
        FAIL("a missing buffer must throw");
    } catch (const Error& e) {
        CHECK((e.kind() == ErrorKind::Io || e.kind() == ErrorKind::Parse));
        CHECK(std::string(e.what()).find(path) != std::string::npos);
    }
}

TEST_CASE("gltfReaderAppliesTranslationRotationScale") {
    GltfBuilder b = test::cubeBuilder();
    // Rotation by 90 degrees about z as a quaternion (x, y, z, w).
    const double h = std::sqrt(0.5);
    b.nodes = {{{"translation", {1, 2, 3}}, {"rotation", {0, 0, h, h}}, {"scale", {2, 3, 4}}}};
    ImportedMesh m = test::readGltfJson(b.build());
    REQUIRE(m.mesh.positions.size() == b.positions.size());
    for (std::size_t i = 0; i < b.positions.size(); ++i) {
        const Vec3 p = b.positions[i];
        const Vec3 scaled{2 * p.x, 3 * p.y, 4 * p.z};
        const Vec3 rotated{-scaled.y, scaled.x, scaled.z};
        checkSameVector(m.mesh.positions[i], rotated + Vec3{1, 2, 3}, 1e-6);
    }
    CHECK(test::signedVolume(m.mesh) == doctest::Approx(24.0));
}

TEST_CASE("gltfReaderAppliesNodeMatrixColumnMajor") {
    GltfBuilder b = test::cubeBuilder();
    // Column-major: x -> y, y -> -x, then translate by (5, 6, 7).
    b.nodes = {{{"matrix", {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}}}};
    ImportedMesh m = test::readGltfJson(b.build());
    REQUIRE(m.mesh.positions.size() == b.positions.size());
    for (std::size_t i = 0; i < b.positions.size(); ++i) {
        const Vec3 p = b.positions[i];
        checkSameVector(m.mesh.positions[i], Vec3{-p.y + 5, p.x + 6, p.z + 7});
    }
    CHECK(test::signedVolume(m.mesh) == doctest::Approx(1.0));
}

TEST_CASE("gltfReaderComposesParentAndChildTransforms") {
    GltfBuilder b = test::cubeBuilder();
    b.nodes = {{{"children", {1}}, {"translation", {10, 0, 0}}}, {{"scale", {2, 2, 2}}, {"mesh", 0}}};
    nlohmann::json doc = b.build();
    doc["scenes"][0]["nodes"] = {0}; // node 1 is a child, not a root
    ImportedMesh m = test::readGltfJson(doc);
    REQUIRE(m.mesh.positions.size() == b.positions.size());
    // Child first: scale, then the parent's translation.
    for (std::size_t i = 0; i < b.positions.size(); ++i)
        checkSameVector(m.mesh.positions[i], b.positions[i] * 2.0 + Vec3{10, 0, 0});
}

TEST_CASE("gltfReaderKeepsOrientationUnderMirroringNode") {
    GltfBuilder b = test::cubeBuilder();
    b.nodes = {{{"scale", {-1, 1, 1}}}};
    ImportedMesh m = test::readGltfJson(b.build());
    REQUIRE(m.mesh.positions.size() == b.positions.size());
    for (std::size_t i = 0; i < b.positions.size(); ++i)
        checkSameVector(m.mesh.positions[i], {-b.positions[i].x, b.positions[i].y, b.positions[i].z});
    // Mirroring alone would turn the closed cube inside out (negative volume).
    CHECK(test::signedVolume(m.mesh) == doctest::Approx(1.0));

    b.nodes = {{{"matrix", {1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}};
    CHECK(test::signedVolume(test::readGltfJson(b.build()).mesh) == doctest::Approx(1.0));
}

TEST_CASE("gltfReaderTriangulatesStripWithAlternatingOrder") {
    GltfBuilder b;
    for (int i = 0; i < 5; ++i) b.positions.push_back({double(i / 2), double(i % 2), 0});
    b.mode = 5;
    ImportedMesh m = test::readGltfJson(b.build());
    const std::vector<Triangle> expected = {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}};
    CHECK(m.mesh.triangles == expected);
    CHECK(m.facesRead == 3);
    CHECK(m.verticesRead == 5);
    // A planar strip keeps one orientation: every triangle's normal points the same way.
    for (const Triangle& t : m.mesh.triangles) {
        const TriangleMesh& g = m.mesh;
        CHECK(cross(g.positions[t[1]] - g.positions[t[0]], g.positions[t[2]] - g.positions[t[0]]).z < 0);
    }
}

TEST_CASE("gltfReaderTriangulatesIndexedFanAroundFirstVertex") {
    GltfBuilder b;
    b.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}};
    b.indices = {0, 1, 2, 3, 4};
    b.mode = 6;
    ImportedMesh m = test::readGltfJson(b.build());
    const std::vector<Triangle> expected = {{1, 2, 0}, {2, 3, 0}, {3, 4, 0}};
    CHECK(m.mesh.triangles == expected);
}

TEST_CASE("gltfReaderReadsNonIndexedTriangles") {
    GltfBuilder b;
    for (int i = 0; i < 6; ++i) b.positions.push_back({double(i), 0, 0});
    ImportedMesh m = test::readGltfJson(b.build());
    const std::vector<Triangle> expected = {{0, 1, 2}, {3, 4, 5}};
    CHECK(m.mesh.triangles == expected);
    CHECK(m.verticesRead == 6);
}

TEST_CASE("gltfReaderInstancesMeshOncePerNode") {
    GltfBuilder b = test::cubeBuilder();
    b.nodes = {nlohmann::json::object(), {{"translation", {3, 0, 0}}}};
    ImportedMesh m = test::readGltfJson(b.build());
    CHECK(m.verticesRead == 2 * b.positions.size());
    CHECK(m.facesRead == 2 * b.indices.size() / 3);
    REQUIRE(m.mesh.positions.size() == 2 * b.positions.size());
    checkValidIndices(m.mesh);
    for (std::size_t i = 0; i < b.positions.size(); ++i)
        checkSameVector(m.mesh.positions[b.positions.size() + i], b.positions[i] + Vec3{3, 0, 0});
    // The second copy's triangles use the second copy's vertices.
    CHECK(m.mesh.triangles.back()[0] >= b.positions.size());
    CHECK(test::signedVolume(m.mesh) == doctest::Approx(2.0));
}

TEST_CASE("gltfReaderSkipsPointAndLinePrimitivesWithNote") {
    GltfBuilder b = test::cubeBuilder();
    nlohmann::json doc = b.build();
    nlohmann::json points = doc["meshes"][0]["primitives"][0];
    points["mode"] = 0;
    doc["meshes"][0]["primitives"].push_back(points);
    ImportedMesh m = test::readGltfJson(doc);
    CHECK(m.facesRead == 12);
    CHECK(m.verticesRead == 8);
    CHECK(hasNote(m, "points/lines"));
}

TEST_CASE("gltfReaderWithoutScenesUsesAllRootNodes") {
    GltfBuilder b = test::cubeBuilder();
    b.nodes = {{{"children", {1}}}, {{"mesh", 0}, {"translation", {0, 0, 5}}}, {{"mesh", 0}}};
    nlohmann::json doc = b.build();
    doc.erase("scenes");
    doc.erase("scene");
    ImportedMesh m = test::readGltfJson(doc);
    // Roots 0 and 2; node 1 comes in once, through its parent.
    CHECK(m.facesRead == 24);
    CHECK(hasNote(m, "no scene"));
}

TEST_CASE("gltfReaderUsesDefaultScene") {
    GltfBuilder b = test::cubeBuilder();
    b.nodes = {nlohmann::json::object(), {{"translation", {0, 0, 5}}}};
    nlohmann::json doc = b.build();
    doc["scenes"] = {{{"nodes", {0}}}, {{"nodes", {0, 1}}}};
    doc["scene"] = 1;
    CHECK(test::readGltfJson(doc).facesRead == 24);
    doc["scene"] = 0;
    CHECK(test::readGltfJson(doc).facesRead == 12);
}

TEST_CASE("gltfReaderAppliesSparsePositions") {
    GltfBuilder b;
    b.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    nlohmann::json doc = b.build();
    // Replace vertex 2 through a sparse substitution stored in a second buffer.
    std::vector<std::uint8_t> sparse;
    GltfBuilder::append(sparse, std::uint32_t(2));
    for (float f : {7.0f, 8.0f, 9.0f}) GltfBuilder::append(sparse, f);
    doc["buffers"].push_back({{"byteLength", sparse.size()}, {"uri", test::dataUri(sparse)}});
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", 4}});
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 4}, {"byteLength", 12}});
    doc["accessors"][0]["sparse"] = {{"count", 1},
                                     {"indices", {{"bufferView", 1}, {"componentType", 5125}}},
                                     {"values", {{"bufferView", 2}}}};
    ImportedMesh m = test::readGltfJson(doc);
    REQUIRE(m.mesh.positions.size() == 3);
    CHECK(m.mesh.positions[1] == Vec3{1, 0, 0});
    CHECK(m.mesh.positions[2] == Vec3{7, 8, 9});
}
