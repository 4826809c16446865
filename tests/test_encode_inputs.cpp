// `encode` takes every input format the readers know (OBJ, PLY, OFF, STL, glTF, GLB, DRC), and
// a glTF scene goes in → .mrm → glTF out in the same place and at the same scale: the node
// transforms are applied on the way in (several primitives and nodes merged into one mesh),
// and the output's surface lies within the stored bound of the transformed input, measured
// independently by `mrmesh compare`.
#include "GltfTestSupport.h"
#include "convert/MeshIO.h"
#include "support/RunCli.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>

using namespace mrmesh;
using namespace mrmesh::test;
namespace fs = std::filesystem;

namespace {

// Binary STL (mrmesh writes no STL): 80-byte header, count, 50 bytes per triangle.
void writeBinaryStl(const fs::path& path, const TriangleMesh& mesh) {
    std::vector<std::uint8_t> out(80, 0);
    GltfBuilder::append(out, std::uint32_t(mesh.triangles.size()));
    for (const Triangle& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) GltfBuilder::append(out, 0.0f); // normal: readers recompute
        for (VertexId v : t)
            for (int k = 0; k < 3; ++k) GltfBuilder::append(out, float(mesh.positions[v][k]));
        GltfBuilder::append(out, std::uint16_t(0));
    }
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(out.data()), std::streamsize(out.size()));
    REQUIRE(f.good());
}

double finalBound(const fs::path& mrm) {
    CliResult i = runCli({"info", mrm.string(), "--json"});
    REQUIRE(i.exitCode == 0);
    return nlohmann::json::parse(i.out)["checkpoints"].back()["error_bound"];
}

// Hausdorff distance between the surfaces, both directions, by `mrmesh compare`.
double hausdorff(const fs::path& a, const fs::path& b) {
    CliResult c = runCli({"compare", a.string(), b.string(), "--json", "--samples", "30000", "--quiet"});
    INFO(c.err);
    REQUIRE(c.exitCode == 0);
    return nlohmann::json::parse(c.out)["hausdorff"];
}

} // namespace

TEST_CASE("encodeTakesEveryInputFormatAndStaysWithinItsBoundOfTheInput") {
    const fs::path dir = scratchDir("encode_inputs");
    const std::string source = sample("cat_head.obj");
    std::vector<fs::path> inputs;
    for (const char* ext : {".obj", ".ply", ".off", ".glb", ".gltf", ".drc"}) {
        const fs::path p = dir / (std::string("cat_head") + ext);
        REQUIRE(runCli({"convert", source, p.string(), "--quiet"}).exitCode == 0);
        inputs.push_back(p);
    }
    inputs.push_back(dir / "cat_head.stl");
    writeBinaryStl(inputs.back(), readMeshFile(source).mesh);

    for (const fs::path& input : inputs) {
        CAPTURE(input.extension().string());
        const fs::path mrm = fs::path(input).replace_extension(".mrm");
        const fs::path back = dir / ("back_" + input.extension().string().substr(1) + ".ply");
        CliResult e =
            runCli({"encode", input.string(), mrm.string(), "--eps1", "1%", "--eps2", "0.5%", "--quiet"});
        INFO(e.err);
        REQUIRE(e.exitCode == 0);
        REQUIRE(runCli({"decode", mrm.string(), back.string(), "--quiet"}).exitCode == 0);
        const double bound = finalBound(mrm);
        // Samples miss a little of the true Hausdorff distance, never add to it.
        CHECK(hausdorff(source, back) <= bound);
    }
}

TEST_CASE("gltfSceneWithTransformedNodesAndTwoPrimitivesRoundTripsInPlaceAndAtScale") {
    const fs::path dir = scratchDir("encode_inputs");
    const TriangleMesh spot = readMeshFile(sample("spot.obj")).mesh;

    // Two primitives (the triangles split in halves) of one mesh, under a parent node that
    // scales and translates and a child that rotates 90° about x and translates.
    GltfBuilder b;
    b.positions = spot.positions;
    for (const Triangle& t : spot.triangles)
        for (VertexId v : t) b.indices.push_back(v);
    nlohmann::json doc = b.build();
    const std::size_t half = 3 * (spot.triangles.size() / 2);
    nlohmann::json& accessors = doc["accessors"];
    nlohmann::json second = accessors[1];
    accessors[1]["count"] = half;
    second["count"] = b.indices.size() - half;
    second["byteOffset"] = half * 4;
    accessors.push_back(second);
    nlohmann::json primitive = doc["meshes"][0]["primitives"][0];
    primitive["indices"] = 2;
    doc["meshes"][0]["primitives"].push_back(primitive);
    const double s = std::sqrt(0.5);
    doc["nodes"] = {
        {{"name", "parent"}, {"scale", {2.5, 2.5, 2.5}}, {"translation", {100, -20, 7}}, {"children", {1}}},
        {{"name", "spot"}, {"mesh", 0}, {"rotation", {s, 0, 0, s}}, {"translation", {1, 2, 3}}}};
    doc["scenes"] = {{{"nodes", {0}}}};
    const fs::path gltf = dir / "scene.gltf";
    std::ofstream(gltf) << doc.dump();

    // The world positions, computed here: parent(T, S) ∘ child(T, R) with R(x, y, z) = (x, −z, y).
    TriangleMesh world = spot;
    for (Vec3& p : world.positions) {
        const Vec3 local(p.x + 0.0, -p.z, p.y);
        p = Vec3(100 + 2.5 * (local.x + 1), -20 + 2.5 * (local.y + 2), 7 + 2.5 * (local.z + 3));
    }
    const fs::path expected = dir / "scene_world.ply";
    writeMeshFile(expected.string(), world, "scene");

    const fs::path mrm = dir / "scene.mrm";
    CliResult e =
        runCli({"encode", gltf.string(), mrm.string(), "--eps1", "1%", "--eps2", "0.5%", "--quiet"});
    INFO(e.err);
    REQUIRE(e.exitCode == 0);
    const double bound = finalBound(mrm);
    for (const char* out : {"scene_back.glb", "scene_back.gltf"}) {
        CAPTURE(out);
        const fs::path back = dir / out;
        REQUIRE(runCli({"decode", mrm.string(), back.string(), "--quiet"}).exitCode == 0);
        const double d = hausdorff(expected, back);
        CHECK(d <= bound);
        // Same place and scale, not merely close: the boxes agree within the bound.
        const BoundingBox want = surfaceBoundingBox(world),
                          got = surfaceBoundingBox(readMeshFile(back.string()).mesh);
        for (int k = 0; k < 3; ++k) {
            CHECK(std::abs(got.min[k] - want.min[k]) <= bound + 1e-5);
            CHECK(std::abs(got.max[k] - want.max[k]) <= bound + 1e-5);
        }
    }
}
