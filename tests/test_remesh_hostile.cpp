// `mrmesh remesh` on hostile inputs: hubs of huge valence and huge coordinates. Each run must
// end, either with a remesh within ε1 (exit 0) or with a clear Error(Mesh) (exit 1): never a
// hang, a crash or a usage error.
#include "support/RunCli.h"
#include "support/Shapes.h"
#include "support/SharedMeshes.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace mrmesh;
using namespace mrmesh::test;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
    return scratchDir("hostile");
}

std::string writeObj(const std::string& name, const TriangleMesh& mesh) {
    fs::path p = tempDir() / name;
    std::ofstream f(p);
    f.precision(17);
    for (const Vec3& v : mesh.positions) f << "v " << v.x << ' ' << v.y << ' ' << v.z << '\n';
    for (const Triangle& t : mesh.triangles)
        f << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    return p.string();
}

// The OBJ at `path` with every coordinate mapped by f.
std::string transformedObj(const fs::path& path, const std::string& name, double (*f)(double)) {
    std::ifstream in(path);
    std::ostringstream out;
    out.precision(17);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) == 0) {
            std::istringstream s(line.substr(2));
            double x, y, z;
            s >> x >> y >> z;
            out << "v " << f(x) << ' ' << f(y) << ' ' << f(z) << '\n';
        } else if (line.rfind("f ", 0) == 0) {
            out << line << '\n';
        }
    }
    fs::path p = tempDir() / name;
    std::ofstream(p) << out.str();
    return p.string();
}

struct Outcome {
    int exitCode;
    std::string err;
};

// Remeshes and checks the promise of whichever way it ended.
Outcome remeshWorksOrFailsCleanly(const std::string& input, const std::string& eps1) {
    INFO(input);
    fs::path out = tempDir() / "out.ply", stats = tempDir() / "stats.json";
    fs::remove(stats);
    CliResult r =
        runCli({"remesh", input, out.string(), "--eps1", eps1, "--stats", stats.string(), "--quiet"});
    INFO(r.err);
    REQUIRE((r.exitCode == 0 || r.exitCode == 1));
    if (r.exitCode == 1) {
        CHECK(r.err.find("mrmesh:") != std::string::npos);
    } else {
        std::ifstream f(stats);
        nlohmann::json s = nlohmann::json::parse(f);
        CHECK(s["eps1_achieved"].get<double>() <= s["eps1_requested"].get<double>());
        CHECK(s["remesh_faces"].get<long long>() == s["base_faces"].get<long long>()
                                                        << (2 * s["level"].get<long long>()));
        CHECK(runCli({"check", out.string()}).exitCode == 0);
    }
    return {r.exitCode, r.err};
}

} // namespace

TEST_CASE("remeshASmallFanIsThreeWedges") {
    // Every tile touches the apex, so the only valid tiling is three wedges of the fan: the
    // site selection must remove its surplus sites instead of adding one per face.
    Outcome o = remeshWorksOrFailsCleanly(writeObj("fan1k.obj", cone(1000, false)), "1%");
    CHECK(o.exitCode == 0);
}

TEST_CASE("remeshHubsOfValenceSixtyThousandEnd" * doctest::test_suite("slow")) {
    for (bool closed : {false, true}) {
        Outcome o = remeshWorksOrFailsCleanly(writeObj("cone60k.obj", cone(60000, closed)), "1%");
        // The closed cone's two hubs alternate between too few tiles and one too many at the apex.
        if (closed) CHECK(o.exitCode == 1);
        if (closed) CHECK(o.err.find("vertex 0") != std::string::npos);
    }
}

TEST_CASE("remeshHubsOfValenceTwoHundredThousandEnd" * doctest::test_suite("slow")) {
    for (bool closed : {false, true})
        remeshWorksOrFailsCleanly(writeObj("cone200k.obj", cone(200000, closed)), "1%");
}

TEST_CASE("remeshHugeCoordinatesWorkOrFailCleanly") {
    const fs::path spot = sourceDir() / "data" / "spot.obj";
    remeshWorksOrFailsCleanly(transformedObj(spot, "spot_far.obj", [](double x) { return x + 1e12; }), "1%");
    remeshWorksOrFailsCleanly(transformedObj(spot, "spot_huge.obj", [](double x) { return x * 1e150; }),
                              "1%");
    remeshWorksOrFailsCleanly(transformedObj(spot, "spot_tiny.obj", [](double x) { return x * 1e-150; }),
                              "1%");
}

TEST_CASE("remeshFarFromTheOriginOrAtExtremeScalesGivesARealBaseComplexWithinEpsilonOne") {
    // A georeferenced scan sits far from the origin; the remesher works in a local frame and
    // must still build a real base complex (not fall back to K⁰ = M) and meet ε1, as the
    // independent `compare` measures in world coordinates.
    const fs::path spot = sourceDir() / "data" / "spot.obj";
    using Map = double (*)(double);
    const std::vector<std::pair<std::string, Map>> cases = {
        {"spot_far2.obj", [](double x) { return x + 1e12; }},
        {"spot_huge2.obj", [](double x) { return x * 1e150; }},
        {"spot_tiny2.obj", [](double x) { return x * 1e-150; }}};
    for (const auto& [name, f] : cases) {
        CAPTURE(name);
        const std::string input = transformedObj(spot, name, f);
        const fs::path out = tempDir() / "framed.ply", stats = tempDir() / "framed.json";
        CliResult r =
            runCli({"remesh", input, out.string(), "--eps1", "1%", "--stats", stats.string(), "--quiet"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const nlohmann::json s = readJsonFile(stats);
        CHECK(s["used_trivial_base"] == false);
        CHECK(s["base_faces"].get<long long>() < 200);
        const double achieved = s["eps1_achieved"];
        CHECK(achieved <= s["eps1_requested"].get<double>());
        // `compare` squares lengths, which leaves double's range at 1e±150; it measures the far case.
        if (name != "spot_far2.obj") continue;
        CliResult c = runCli({"compare", input, out.string(), "--json", "--samples", "50000"});
        REQUIRE(c.exitCode == 0);
        CHECK(nlohmann::json::parse(c.out)["hausdorff"].get<double>() <= achieved);
    }
}
