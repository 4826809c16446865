// `--knots fit|interpolate` on remesh and encode (codec/encode/remesh/resampling/KnotFitting.h).
#include "mesh/TriangleMesh.h"
#include "support/BaseComplexChecks.h"
#include "support/ReadForTests.h"
#include "support/RunCli.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace mrmesh;
namespace fs = std::filesystem;

namespace {

nlohmann::json remeshStats(const std::string& input, const fs::path& out, const std::string& eps1,
                           const std::string& knots) {
    const fs::path stats = out.string() + ".json";
    const test::CliResult r = test::runCli({"remesh", input, out.string(), "--eps1", eps1, "--knots", knots,
                                            "--stats", stats.string(), "--quiet"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    return nlohmann::json::parse(std::ifstream(stats));
}

} // namespace

TEST_CASE("remeshKnotsFitReachesACoarserLevelThanInterpolationWithinAnIndependentlyCheckedBound") {
    // spot: with interpolated knots, a tolerance just below the error of level J − 1 needs J; a
    // fitted J − 1 meets it. Either way the bound written is that of the vertices written.
    const std::string spot = test::sample("spot.obj");
    const fs::path dir = test::scratchDir("knots");
    const nlohmann::json plain = remeshStats(spot, dir / "plain.obj", "1%", "interpolate");
    CHECK(plain["knot_fitting_rounds"] == 0);
    const auto errors = plain["error_per_level"].get<std::vector<double>>();
    const int level = plain["level"];
    REQUIRE(level >= 2);
    // 5% below level J − 1's interpolating error: interpolation needs level J again.
    const double eps1 = 0.95 * errors[level - 1];
    const std::string eps1Text = std::to_string(eps1);
    const nlohmann::json interpolated = remeshStats(spot, dir / "interpolated.obj", eps1Text, "interpolate");
    const nlohmann::json fitted = remeshStats(spot, dir / "fitted.obj", eps1Text, "fit");
    MESSAGE("spot at " << eps1 << ": interpolated J = " << interpolated["level"] << ", fitted J = "
                       << fitted["level"] << " (" << fitted["knot_fitting_rounds"] << " rounds)");
    CHECK(interpolated["level"] == level);
    CHECK(interpolated["knot_fitting_rounds"] == 0);
    CHECK(fitted["level"] < level);
    CHECK(fitted["knot_fitting_rounds"] > 0);
    const TriangleMesh input = test::readCleanMesh(spot);
    for (const char* name : {"interpolated", "fitted"}) {
        CAPTURE(name);
        const nlohmann::json& s = std::string(name) == "fitted" ? fitted : interpolated;
        const double bound = s["eps1_achieved"];
        CHECK(bound <= eps1);
        test::checkRemeshBoundIndependently(
            input, test::readCleanMesh((dir / (std::string(name) + ".obj")).string()), bound);
    }
}

TEST_CASE("knotsOptionTakesFitOrInterpolateAndRefusesOtherValues") {
    const std::string spot = test::sample("spot.obj");
    const fs::path dir = test::scratchDir("knots");
    for (const char* command : {"remesh", "encode"}) {
        for (const char* bad : {"", "on", "Fit", "interpolated"}) {
            CAPTURE(command);
            CAPTURE(bad);
            const fs::path out = dir / (std::string(command) == "remesh" ? "bad.obj" : "bad.mrm");
            const test::CliResult r = test::runCli({command, spot, out.string(), "--knots", bad, "--quiet"});
            CHECK(r.exitCode == 2);
            CHECK(r.err.find("--knots") != std::string::npos);
        }
    }
    const fs::path stats = dir / "encode.json";
    const test::CliResult r = test::runCli({"encode", spot, (dir / "spot.mrm").string(), "--eps1", "2%",
                                            "--knots", "interpolate", "--stats", stats.string(), "--quiet"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(nlohmann::json::parse(std::ifstream(stats))["knot_fitting_rounds"] == 0);
}
