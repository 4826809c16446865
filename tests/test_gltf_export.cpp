// glTF, GLB and Draco export: what mrmesh writes, its own readers read back (same triangles
// and positions to float rounding, Draco within the reported quantization error); node names;
// the MSFT_lod chain of `export`; and the encode → decode .glb round trip keeps the box.
#include "GltfTestSupport.h"
#include "convert/DracoEncode.h"
#include "convert/GltfWriter.h"
#include "convert/MeshIO.h"
#include "support/RunCli.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

using namespace mrmesh;
using namespace mrmesh::test;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
    return scratchDir("gltf_export");
}

Vec3 asFloat(const Vec3& p) {
    return {double(float(p.x)), double(float(p.y)), double(float(p.z))};
}

// The read mesh's vertices matched to the original's nearest ones (each within `tolerance`),
// and its triangles, so mapped, equal the original's as sets of rotated triples: the same
// surface whatever order Draco put points and faces in.
void checkSameSurface(const TriangleMesh& original, const TriangleMesh& read, double tolerance) {
    REQUIRE(read.triangles.size() == original.triangles.size());
    std::vector<VertexId> match(read.positions.size());
    double worst = 0;
    for (std::size_t i = 0; i < read.positions.size(); ++i) {
        double best = INFINITY;
        for (std::size_t j = 0; j < original.positions.size(); ++j) {
            const double d = norm(read.positions[i] - asFloat(original.positions[j]));
            if (d < best) best = d, match[i] = VertexId(j);
        }
        worst = std::max(worst, best);
    }
    CHECK(worst <= tolerance);
    auto canonical = [](Triangle t) {
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        return t;
    };
    std::multiset<Triangle> expected, got;
    for (const Triangle& t : original.triangles) expected.insert(canonical(t));
    for (const Triangle& t : read.triangles) got.insert(canonical({match[t[0]], match[t[1]], match[t[2]]}));
    CHECK(got == expected);
}

// A small closed mesh with distinct, well-separated vertices (so nearest matching is exact).
TriangleMesh spotMesh() {
    return readMeshFile(sample("spot.obj")).mesh;
}

struct EncodedSpot {
    fs::path mrm;
    nlohmann::json info;
};

const EncodedSpot& encodedSpot() {
    static const EncodedSpot e = [] {
        EncodedSpot s;
        s.mrm = tempDir() / "spot.mrm";
        CliResult r = runCli(
            {"encode", sample("spot.obj"), s.mrm.string(), "--eps1", "1%", "--eps2", "0.7%", "--quiet"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        CliResult i = runCli({"info", s.mrm.string(), "--json"});
        REQUIRE(i.exitCode == 0);
        s.info = nlohmann::json::parse(i.out);
        return s;
    }();
    return e;
}

} // namespace

TEST_CASE("gltfAndGlbWrittenByMrmeshReadBackWithTheSameTrianglesAndFloatPositions") {
    const TriangleMesh mesh = spotMesh();
    for (const char* name : {"plain.glb", "plain.gltf"}) {
        CAPTURE(name);
        const fs::path path = tempDir() / name;
        writeMeshFile(path.string(), mesh, "spot");
        const ImportedMesh read = readMeshFile(path.string());
        REQUIRE(read.mesh.positions.size() == mesh.positions.size());
        CHECK(read.mesh.triangles == mesh.triangles);
        bool same = true;
        for (std::size_t v = 0; v < mesh.positions.size(); ++v)
            same &= read.mesh.positions[v] == asFloat(mesh.positions[v]);
        CHECK(same);
    }
}

TEST_CASE("gltfUsesShortIndicesWhenTheyFitAndHasPositionMinMaxAndUnitNormals") {
    const fs::path path = tempDir() / "accessors.gltf";
    writeMeshFile(path.string(), spotMesh(), "spot");
    const nlohmann::json doc = gltfJson(path.string());
    CHECK(doc["asset"]["generator"] == "mrmesh");
    const nlohmann::json& prim = doc["meshes"][0]["primitives"][0];
    const nlohmann::json& position = doc["accessors"][prim["attributes"]["POSITION"].get<int>()];
    CHECK(position["min"].size() == 3);
    CHECK(position["max"].size() == 3);
    CHECK(doc["accessors"][prim["indices"].get<int>()]["componentType"] == 5123); // UNSIGNED_SHORT
    CHECK(prim["attributes"].contains("NORMAL"));
    CHECK(doc["buffers"][0]["uri"].get<std::string>().rfind("data:application/octet-stream;base64,", 0) == 0);
    std::vector<float> xyz;
    const TriangleMesh mesh = spotMesh();
    GltfLevel level = gltfLevelFromMesh(mesh);
    for (std::size_t v = 0; v < level.normals.size(); v += 3) {
        const double len = std::hypot(level.normals[v], level.normals[v + 1], level.normals[v + 2]);
        REQUIRE(std::abs(len - 1) < 1e-6);
    }
}

TEST_CASE("dracoGltfReadsBackWithinTheReportedQuantizationError") {
    const TriangleMesh mesh = spotMesh();
    GltfLevel level = gltfLevelFromMesh(mesh);
    const double diagonal = surfaceBoundingBox(mesh).diagonal();
    const DracoQuantization q = chooseDracoBits(positionRange(level.positions), 1e-4 * diagonal);
    REQUIRE(q.met);
    CHECK(q.error <= 1e-4 * diagonal);
    CHECK(dracoPositionError(positionRange(level.positions), q.bits - 1) > 1e-4 * diagonal); // fewest bits
    level.dracoBits = q.bits;
    for (bool binary : {true, false}) {
        CAPTURE(binary);
        GltfDocument document;
        document.nodeName = "spot";
        document.binary = binary;
        document.levels.push_back(level);
        const fs::path path = tempDir() / (binary ? "draco.glb" : "draco.gltf");
        writeFileBytes(path.string(), encodeGltf(document));
        const nlohmann::json doc = gltfJson(path.string());
        CHECK(doc["extensionsRequired"] == nlohmann::json::array({"KHR_draco_mesh_compression"}));
        const nlohmann::json& prim = doc["meshes"][0]["primitives"][0];
        CHECK(prim["extensions"].contains("KHR_draco_mesh_compression"));
        CHECK_FALSE(doc["accessors"][prim["attributes"]["POSITION"].get<int>()].contains("bufferView"));
        const ImportedMesh read = readMeshFile(path.string());
        // Float rounding of the dequantized value comes on top of the grid error.
        checkSameSurface(mesh, read.mesh, q.error + 1e-6 * diagonal);
    }
}

TEST_CASE("drcWrittenByMrmeshReadsBackWithExactFloatPositions") {
    const TriangleMesh mesh = spotMesh();
    const fs::path path = tempDir() / "spot.drc";
    writeMeshFile(path.string(), mesh);
    const ImportedMesh read = readMeshFile(path.string());
    CHECK(read.format == "drc");
    checkSameSurface(mesh, read.mesh, 0.0);
    // Quantized, within the error the rule reports.
    GltfLevel level = gltfLevelFromMesh(mesh);
    const DracoQuantization q =
        chooseDracoBits(positionRange(level.positions), 1e-3 * surfaceBoundingBox(mesh).diagonal());
    writeFileBytes(path.string(), encodeDrc(mesh, q.bits));
    checkSameSurface(mesh, readMeshFile(path.string()).mesh, q.error * (1 + 1e-6) + 1e-6);
}

TEST_CASE("convertAndDecodeNameTheGltfNodeAfterTheInput") {
    const fs::path glb = tempDir() / "converted.glb";
    CliResult c = runCli({"convert", sample("spot.obj"), glb.string(), "--quiet"});
    INFO(c.err);
    REQUIRE(c.exitCode == 0);
    CHECK(gltfJson(glb.string())["nodes"][0]["name"] == "spot");

    const fs::path decoded = tempDir() / "decoded.gltf";
    CliResult d = runCli({"decode", encodedSpot().mrm.string(), decoded.string()});
    INFO(d.err);
    REQUIRE(d.exitCode == 0);
    const nlohmann::json doc = gltfJson(decoded.string());
    CHECK(doc["nodes"][0]["name"] == "spot.obj"); // the name encode stored: the input's file name
    CHECK(doc["scenes"][0]["nodes"] == nlohmann::json::array({0}));
}

TEST_CASE("exportWritesAnMsftLodChainWithDecreasingCoverageAndFaces") {
    const std::vector<std::vector<std::string>> specs = {{"--lods", "3"}, {"--lods", "5%,2%,1.9%"}};
    for (const auto& spec : specs) {
        for (bool draco : {false, true}) {
            CAPTURE(spec[1]);
            CAPTURE(draco);
            const fs::path out = tempDir() / (draco ? "lods_draco.glb" : "lods.glb");
            std::vector<std::string> args = {"export", encodedSpot().mrm.string(), out.string(), spec[0],
                                             spec[1]};
            if (draco) args.push_back("--draco");
            CliResult r = runCli(args);
            INFO(r.err);
            REQUIRE(r.exitCode == 0);
            const nlohmann::json doc = gltfJson(out.string());
            const std::size_t n = doc["nodes"].size();
            REQUIRE(n >= 2);
            CHECK(doc["meshes"].size() == n);
            CHECK(doc["scenes"][0]["nodes"] == nlohmann::json::array({0}));
            CHECK(std::find(doc["extensionsUsed"].begin(), doc["extensionsUsed"].end(), "MSFT_lod") !=
                  doc["extensionsUsed"].end());
            const nlohmann::json& node = doc["nodes"][0];
            nlohmann::json ids = nlohmann::json::array();
            for (std::size_t i = 1; i < n; ++i) ids.push_back(i);
            CHECK(node["extensions"]["MSFT_lod"]["ids"] == ids);
            const nlohmann::json& coverage = node["extras"]["MSFT_screencoverage"];
            REQUIRE(coverage.size() == n);
            for (std::size_t i = 0; i + 1 < n; ++i)
                CHECK(coverage[i].get<double>() > coverage[i + 1].get<double>());
            CHECK(coverage[n - 1] == 0.0);
            for (std::size_t i = 0; i + 1 < n; ++i) {
                const nlohmann::json& finer = doc["nodes"][i]["extras"]["mrmesh"];
                const nlohmann::json& coarser = doc["nodes"][i + 1]["extras"]["mrmesh"];
                CHECK(finer["faces"].get<long long>() > coarser["faces"].get<long long>());
                CHECK(finer["error_bound"].get<double>() < coarser["error_bound"].get<double>());
                CHECK(doc["meshes"][i]["extras"]["mrmesh"] == finer);
            }
            // The reader takes the scene, so it reads the finest level.
            const ImportedMesh read = readMeshFile(out.string());
            CHECK(read.mesh.triangles.size() == node["extras"]["mrmesh"]["faces"].get<std::size_t>());
        }
    }
}

TEST_CASE("screenCoverageIsTheAreaAtWhichTheNextCoarserLevelStaysUnderAPixel") {
    const double diagonal = 1080;
    const std::vector<double> c = lodScreenCoverage({0.1, 2, 4}, diagonal);
    REQUIRE(c.size() == 3);
    CHECK(c[0] == doctest::Approx(0.25));   // (1080 / (1080·2))²
    CHECK(c[1] == doctest::Approx(0.0625)); // (1080 / (1080·4))²
    CHECK(c[2] == 0.0);
    CHECK(lodScreenCoverage({0.1, 0.5}, diagonal)[0] == 1.0); // clamped
}

TEST_CASE("spotEncodedThenDecodedToGlbKeepsItsBoundingBoxWithinTheStoredBound") {
    const BoundingBox input = surfaceBoundingBox(spotMesh());
    for (bool draco : {false, true}) {
        CAPTURE(draco);
        const fs::path out = tempDir() / (draco ? "roundtrip_draco.glb" : "roundtrip.glb");
        std::vector<std::string> args = {"decode", encodedSpot().mrm.string(), out.string()};
        if (draco) args.push_back("--draco");
        CliResult r = runCli(args);
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        if (draco) CHECK(r.err.find("Draco: ") != std::string::npos);
        const nlohmann::json extras = gltfJson(out.string())["nodes"][0]["extras"]["mrmesh"];
        const double bound = extras["error_bound"];
        const double stored = encodedSpot().info["checkpoints"].back()["error_bound"];
        if (draco) {
            CHECK(bound == doctest::Approx(stored + extras["draco_error"].get<double>()));
            CHECK(extras["draco_error"].get<double>() <= 0.1 * stored);
        } else {
            CHECK(bound == doctest::Approx(stored));
        }
        const BoundingBox box = surfaceBoundingBox(readMeshFile(out.string()).mesh);
        const double slack = bound + 1e-6 * input.diagonal(); // float output
        for (int k = 0; k < 3; ++k) {
            CHECK(std::abs(box.min[k] - input.min[k]) <= slack);
            CHECK(std::abs(box.max[k] - input.max[k]) <= slack);
        }
        CHECK(box.diagonal() == doctest::Approx(input.diagonal()).epsilon(0.05));
    }
}
