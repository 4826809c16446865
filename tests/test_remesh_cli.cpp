// `mrmesh remesh` end to end, checked with the independent `mrmesh compare` and `check`.
#include "support/RunCli.h"
#include "support/SharedMeshes.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace mrmesh::test;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
    return scratchDir("remesh");
}

// Remeshes `input`, then checks every promise of the remesh against independent measurements.
void checkRemesh(const std::string& input, const std::string& eps1, const std::string& sampling) {
    INFO(input << " eps1=" << eps1 << " sampling=" << sampling);
    fs::path out = tempDir() / ("remesh_" + sampling + ".ply"), stats = tempDir() / "stats.json";
    CliResult r = runCli({"remesh", input, out.string(), "--eps1", eps1, "--sampling", sampling, "--stats",
                          stats.string(), "--quiet"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    nlohmann::json s = readJsonFile(stats);
    for (const char* key : {"tiles", "base_faces", "level", "eps1_requested", "eps1_achieved", "diagonal",
                            "seconds", "peak_memory_bytes"})
        CHECK(s.contains(key));
    CHECK(s["seconds"].contains("total"));
    const double achieved = s["eps1_achieved"], requested = s["eps1_requested"];
    CHECK(achieved <= requested);
    CHECK(s["used_trivial_base"] == false);

    // Subdivision connectivity: r·4^J faces.
    const long long level = s["level"], baseFaces = s["base_faces"];
    CHECK(s["remesh_faces"].get<long long>() == baseFaces << (2 * level));

    // Same topology as the input, as `check` sees both.
    nlohmann::json in = nlohmann::json::parse(runCli({"check", input, "--json"}).out);
    CliResult rc = runCli({"check", out.string(), "--json"});
    REQUIRE(rc.exitCode == 0);
    nlohmann::json re = nlohmann::json::parse(rc.out);
    CHECK(re["components"] == in["components"]);
    CHECK(re["boundary_loops"] == in["boundary_loops"]);
    CHECK(re["genus"] == in["genus"]);
    CHECK(re["faces"] == s["remesh_faces"]);

    // The exact bound is a parametric L∞ distance, which bounds the Hausdorff distance; the
    // sampled Hausdorff distance bounds it from below. So measured <= achieved, to rounding.
    CliResult c = runCli({"compare", input, out.string(), "--json", "--samples", "200000"});
    REQUIRE(c.exitCode == 0);
    nlohmann::json d = nlohmann::json::parse(c.out);
    CHECK(d["hausdorff"].get<double>() <= achieved * (1 + 1e-9) + 1e-12 * s["diagonal"].get<double>());
    // And the bound is not vacuous: the measured distance is a good share of it.
    CHECK(d["hausdorff"].get<double>() >= 0.2 * achieved);
}

} // namespace

TEST_CASE("remeshSampleMeshesMeetEpsilonOneUnderIndependentMeasurement") {
    checkRemesh((sourceDir() / "data" / "cat_head.obj").string(), "1%", "hybrid");
    checkRemesh((sourceDir() / "data" / "spot.obj").string(), "0.5%", "hybrid");
}

TEST_CASE("remeshEverySamplingStrategyMeetsEpsilonOne") {
    for (const char* sampling : {"param", "geom", "hybrid"})
        checkRemesh((sourceDir() / "data" / "spot.obj").string(), "1%", sampling);
}

TEST_CASE("remeshSharedMeshesOfEveryGenusAndWithBoundaries") {
    for (const char* name :
         {"holes3.off", "fertility.off", "torus.obj", "double_torus.obj", "camelhead.off"}) {
        std::string path = requireSharedMesh(name);
        if (path.empty()) return;
        checkRemesh(path, "1%", "hybrid");
    }
}

TEST_CASE("remeshOpenMeshesAndSeveralComponents") {
    // face.obj: one boundary loop; Avocado: two components.
    for (const char* name : {"face.obj", "gltf_Avocado/Avocado.gltf"}) {
        std::string path = requireSharedMesh(name);
        if (path.empty()) return;
        checkRemesh(path, "1%", "hybrid");
    }
    // teapot: four components with holes and sharp spout and knob. With its 24 base faces the
    // error falls slowly with J (about 4% at J = 5), so it is checked at a tolerance J <= 7 meets.
    std::string teapot = requireSharedMesh("teapot.obj");
    if (!teapot.empty()) checkRemesh(teapot, "5%", "hybrid");
}

TEST_CASE("remeshWritesEveryDebugStage") {
    fs::path dir = tempDir() / "debug";
    CliResult r =
        runCli({"remesh", (sourceDir() / "data" / "cat_head.obj").string(), (tempDir() / "c.obj").string(),
                "--eps1", "2%", "--debug-dir", dir.string(), "--quiet"});
    REQUIRE(r.exitCode == 0);
    for (const char* stage : {"1b_tiles.ply", "1c_initial_paths.ply", "1d_straightened.ply",
                              "1e_base_mesh.ply", "1f_remesh.ply"}) {
        INFO(stage);
        CliResult c = runCli({"check", (dir / stage).string(), "--json"});
        CHECK(c.exitCode != 2); // a readable PLY (the path stages add loose line vertices)
    }
}

TEST_CASE("remeshRefusesAnUnreachableToleranceWithExitOne") {
    CliResult r = runCli({"remesh", (sourceDir() / "data" / "spot.obj").string(),
                          (tempDir() / "x.ply").string(), "--eps1", "0.0001%", "--max-level", "2"});
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("cannot be met") != std::string::npos);
}

TEST_CASE("remeshUsageErrorsExitTwo") {
    std::string spot = (sourceDir() / "data" / "spot.obj").string();
    CHECK(runCli({"remesh", spot, (tempDir() / "x.ply").string(), "--sampling", "fancy"}).exitCode == 2);
    CHECK(runCli({"remesh", spot, (tempDir() / "x.ply").string(), "--eps1", "-1"}).exitCode == 2);
    CHECK(runCli({"remesh", spot, (tempDir() / "x.stl").string()}).exitCode == 2);
}

namespace {

std::string writeObj(const std::string& name, const std::string& text) {
    fs::path p = tempDir() / name;
    std::ofstream(p) << text;
    return p.string();
}

} // namespace

TEST_CASE("remeshTinyInputsAreTheirOwnBaseComplexAndExact") {
    const std::pair<const char*, const char*> inputs[] = {
        {"tetrahedron.obj", "v 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n"},
        {"triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
        {"needles.obj", "v 0 0 0\nv 1 0 0\nv 0.5 0.000001 0\nv 0.5 1 0\nf 1 2 3\nf 1 3 4\nf 3 2 4\n"},
    };
    for (auto [name, text] : inputs) {
        INFO(std::string(name));
        fs::path stats = tempDir() / "tiny.json";
        CliResult r = runCli({"remesh", writeObj(name, text), (tempDir() / "tiny.ply").string(), "--eps1",
                              "0.5%", "--stats", stats.string(), "--quiet"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        nlohmann::json s = readJsonFile(stats);
        // The input itself, or a tiling as coarse, is the base complex: exact at level 0.
        CHECK(s["level"] == 0);
        CHECK(s["base_faces"].get<long long>() <= s["input_faces"].get<long long>());
        CHECK(s["eps1_achieved"].get<double>() <= 1e-12 * s["diagonal"].get<double>());
    }
}

TEST_CASE("remeshNearDuplicateSeamWorksOrFailsCleanly") {
    // A 12x12 grid whose middle column is duplicated 1e-9 away: two sheets along a hairline
    // crack, the shape an unwelded scan seam has.
    std::string obj;
    const int n = 12;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            obj += "v " + std::to_string(i / double(n)) + " " + std::to_string(j / double(n)) + " 0\n";
    const int base = (n + 1) * (n + 1);
    for (int j = 0; j <= n; ++j)
        obj += "v " + std::to_string(0.5 + 1e-9) + " " + std::to_string(j / double(n)) + " 0\n";
    auto id = [&](int i, int j) { return j * (n + 1) + i + 1; };
    auto right = [&](int i, int j) { return i == n / 2 ? base + j + 1 : id(i, j); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            auto v = [&](int a, int b) { return std::to_string(i >= n / 2 ? right(a, b) : id(a, b)); };
            obj += "f " + v(i, j) + " " + v(i + 1, j) + " " + v(i + 1, j + 1) + "\n";
            obj += "f " + v(i, j) + " " + v(i + 1, j + 1) + " " + v(i, j + 1) + "\n";
        }
    CliResult r = runCli({"remesh", writeObj("seam.obj", obj), (tempDir() / "seam.ply").string(), "--eps1",
                          "1%", "--max-level", "5", "--quiet"});
    INFO(r.err);
    CHECK((r.exitCode == 0 || r.exitCode == 1));
    if (r.exitCode == 1) CHECK(!r.err.empty());
}

TEST_CASE("remeshBunnyWithItsFiveHolesAtThePapersTolerance" * doctest::test_suite("slow")) {
    // The paper's Table 2 bunny (69,473 faces, 5 holes): 162 base triangles and J = 5 at 0.5%.
    std::string path = requireSharedMesh("bunny.ply");
    if (path.empty()) return;
    checkRemesh(path, "0.5%", "hybrid");
    fs::path stats = tempDir() / "stats.json"; // written by the hybrid run above
    nlohmann::json s = readJsonFile(stats);
    CHECK(s["base_faces"].get<int>() <= 200);
    CHECK(s["level"].get<int>() <= 5);
}
