// `mrmesh encode / decode / info` end to end: every stored bound checked against the
// independent `mrmesh compare` on the original input, every decode mode, prefixes, corruption.
#include "support/RunCli.h"
#include "support/SharedMeshes.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

using namespace mrmesh::test;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
    return scratchDir("codec");
}

std::vector<char> readBytes(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& p, const std::vector<char>& b) {
    std::ofstream f(p, std::ios::binary);
    f.write(b.data(), std::streamsize(b.size()));
}

struct Encoded {
    fs::path mrm;
    nlohmann::json stats, info;
};

Encoded encode(const std::string& input, const std::string& eps1, const std::string& eps2,
               const std::string& tag) {
    Encoded e;
    e.mrm = tempDir() / (tag + ".mrm");
    const fs::path stats = tempDir() / (tag + ".json");
    CliResult r = runCli({"encode", input, e.mrm.string(), "--eps1", eps1, "--eps2", eps2, "--stats",
                          stats.string(), "--quiet"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    e.stats = readJsonFile(stats);
    CliResult i = runCli({"info", e.mrm.string(), "--json"});
    REQUIRE(i.exitCode == 0);
    e.info = nlohmann::json::parse(i.out);
    return e;
}

// Hausdorff distance between the input and a decoded mesh, by `mrmesh compare`.
double measure(const std::string& input, const fs::path& decoded) {
    CliResult c = runCli({"compare", input, decoded.string(), "--json", "--samples", "100000"});
    INFO(c.err);
    REQUIRE(c.exitCode == 0);
    return nlohmann::json::parse(c.out)["hausdorff"];
}

// Every checkpoint, decoded from its byte prefix, is within its stored bound of the input.
void checkBoundsAtEveryCheckpoint(const std::string& input, const Encoded& e) {
    const nlohmann::json& cps = e.info["checkpoints"];
    REQUIRE(cps.size() >= 2);
    for (std::size_t k = 0; k < cps.size(); ++k) {
        CAPTURE(k);
        const fs::path out = tempDir() / ("cp" + std::to_string(k) + ".ply");
        CliResult d = runCli({"decode", e.mrm.string(), out.string(), "--bytes",
                              std::to_string(cps[k]["bytes"].get<long long>())});
        INFO(d.err);
        REQUIRE(d.exitCode == 0);
        CHECK(d.err.find("checkpoint " + std::to_string(k) + " ") != std::string::npos);
        const double bound = cps[k]["error_bound"], measured = measure(input, out);
        CHECK(measured <= bound);
        CHECK(measured > 0.05 * bound); // the bound is not vacuous
        nlohmann::json c = nlohmann::json::parse(runCli({"check", out.string(), "--json"}).out);
        CHECK(c["faces"] == cps[k]["faces"]);
    }
}

} // namespace

TEST_CASE("encodeStatsAndInfoReportTheDocumentedFields") {
    Encoded e = encode(sample("spot.obj"), "1%", "0.7%", "fields");
    for (const char* key :
         {"base_faces", "level", "coefficients", "bytes", "eps1", "eps2", "eps_bound", "seconds"})
        CHECK(e.stats.contains(key));
    CHECK(e.stats["seconds"].contains("total"));
    CHECK(e.stats["bytes"].get<long long>() == (long long)fs::file_size(e.mrm));
    CHECK(e.stats["eps_bound"].get<double>() <=
          e.stats["eps1"].get<double>() + e.stats["eps2"].get<double>() * (1 + 1e-9) + 1e-6);
    CHECK(e.info.contains("diagonal"));
    for (const auto& c : e.info["checkpoints"])
        for (const char* key : {"coefficients", "faces", "bytes", "error_bound"}) CHECK(c.contains(key));
    CHECK(e.info["checkpoints"].back()["coefficients"] == e.stats["coefficients"]);
    CHECK(e.info["checkpoints"].back()["bytes"].get<long long>() < (long long)fs::file_size(e.mrm));
    CliResult text = runCli({"info", e.mrm.string()});
    CHECK(text.exitCode == 0);
    CHECK(text.out.find("format version 2") != std::string::npos);
}

TEST_CASE("everyCheckpointOfTheSampleMeshesIsWithinItsStoredBound") {
    checkBoundsAtEveryCheckpoint(sample("spot.obj"), encode(sample("spot.obj"), "0.5%", "0.7%", "spot"));
    checkBoundsAtEveryCheckpoint(sample("cat_head.obj"), encode(sample("cat_head.obj"), "1%", "0.5%", "cat"));
}

TEST_CASE("everyCheckpointOfTheBunnyIsWithinItsStoredBound" * doctest::test_suite("slow")) {
    const std::string bunny = requireSharedMesh("bunny.ply");
    if (bunny.empty()) return;
    checkBoundsAtEveryCheckpoint(bunny, encode(bunny, "0.5%", "0.7%", "bunny"));
}

TEST_CASE("decodeModesPickTheDocumentedCheckpoint") {
    Encoded e = encode(sample("spot.obj"), "1%", "0.3%", "modes");
    const nlohmann::json& cps = e.info["checkpoints"];
    const int J = e.info["levels"];
    const long long r = e.info["base_faces"];
    const fs::path out = tempDir() / "mode.ply";
    auto facesOf = [&] {
        return nlohmann::json::parse(runCli({"check", out.string(), "--json"}).out)["faces"];
    };
    for (int j = 0; j <= J; ++j) {
        CAPTURE(j);
        REQUIRE(runCli({"decode", e.mrm.string(), out.string(), "--level", std::to_string(j)}).exitCode == 0);
        CHECK(facesOf().get<long long>() == r << (2 * j));
    }
    CHECK(runCli({"decode", e.mrm.string(), out.string(), "--level", std::to_string(J + 1)}).exitCode == 1);

    // --tolerance: the first checkpoint meeting it.
    const double tol = cps[cps.size() / 2]["error_bound"];
    char tolText[32]; // all digits: std::to_string's six decimals could round below the bound
    std::snprintf(tolText, sizeof tolText, "%.17g", tol * 1.0000001);
    CliResult t = runCli({"decode", e.mrm.string(), out.string(), "--tolerance", tolText});
    REQUIRE(t.exitCode == 0);
    std::size_t first = 0;
    while (cps[first]["error_bound"].get<double>() > tol * 1.0000001) ++first;
    CHECK(t.err.find("checkpoint " + std::to_string(first) + " ") != std::string::npos);
    CHECK(runCli({"decode", e.mrm.string(), out.string(), "--tolerance", "0.0000001%"}).exitCode == 1);

    // --faces: the last checkpoint within the budget.
    const long long budget = cps[cps.size() - 2]["faces"];
    REQUIRE(runCli({"decode", e.mrm.string(), out.string(), "--faces", std::to_string(budget)}).exitCode ==
            0);
    CHECK(facesOf().get<long long>() <= budget);
    CHECK(runCli({"decode", e.mrm.string(), out.string(), "--faces", "1"}).exitCode == 1);
    CHECK(runCli({"decode", e.mrm.string(), out.string(), "--faces", "5", "--level", "1"}).exitCode == 2);
}

TEST_CASE("everyTruncatedPrefixDecodesToItsLastCompleteCheckpointOrFailsCleanly") {
    Encoded e = encode(sample("cat_head.obj"), "1%", "1%", "prefix");
    const std::vector<char> bytes = readBytes(e.mrm);
    const nlohmann::json& cps = e.info["checkpoints"];
    const fs::path cut = tempDir() / "cut.mrm", out = tempDir() / "cut.ply";
    const std::size_t stride = std::max<std::size_t>(1, bytes.size() / 150);
    for (std::size_t n = 0; n <= bytes.size(); n += (n < 64 ? 1 : stride)) {
        CAPTURE(n);
        writeBytes(cut, std::vector<char>(bytes.begin(), bytes.begin() + std::ptrdiff_t(n)));
        CliResult d = runCli({"decode", cut.string(), out.string()});
        std::size_t expected = 0;
        bool any = false;
        for (std::size_t k = 0; k < cps.size(); ++k)
            if (cps[k]["bytes"].get<std::size_t>() <= n) {
                expected = k;
                any = true;
            }
        if (!any) {
            CHECK(d.exitCode == 2);
            CHECK(!d.err.empty());
            continue;
        }
        INFO(d.err);
        REQUIRE(d.exitCode == 0);
        CHECK(d.err.find("checkpoint " + std::to_string(expected) + " ") != std::string::npos);
    }
}

TEST_CASE("aCorruptedByteIsReportedAsAChecksumMismatch") {
    Encoded e = encode(sample("cat_head.obj"), "1%", "1%", "corrupt");
    std::vector<char> bytes = readBytes(e.mrm);
    const fs::path bad = tempDir() / "bad.mrm", out = tempDir() / "bad.ply";
    // Inside the base complex, a segment and the checkpoint table: payload bytes, so the CRC
    // is what catches them.
    const long long firstSegment = e.info["checkpoints"][0]["bytes"];
    for (std::size_t at :
         {std::size_t(150), std::size_t(firstSegment - 20), std::size_t(firstSegment + 30)}) {
        CAPTURE(at);
        std::vector<char> b = bytes;
        b[at] ^= 0x10;
        writeBytes(bad, b);
        CliResult d = runCli({"decode", bad.string(), out.string()});
        CHECK(d.exitCode == 2);
        CHECK(d.err.find("checksum") != std::string::npos);
    }
}

TEST_CASE("decodeRejectsFilesThatAreNotMrm") {
    const fs::path out = tempDir() / "x.ply";
    CliResult d = runCli({"decode", sample("spot.obj"), out.string()});
    CHECK(d.exitCode == 2);
    CHECK(!d.err.empty());
    CHECK(runCli({"info", (tempDir() / "missing.mrm").string()}).exitCode == 2);
}

TEST_CASE("infoEscapesControlCharactersOfTheStoredName") {
    // The stored name is the input's file name, which may hold any byte but '/' and NUL: an
    // escape sequence in it must not reach the terminal through `info`.
    const fs::path input = tempDir() / "spot\x1b[31m\tred.obj";
    fs::copy_file(sample("spot.obj"), input, fs::copy_options::overwrite_existing);
    const fs::path mrm = tempDir() / "named.mrm";
    CliResult r = runCli({"encode", input.string(), mrm.string(), "--eps1", "2%", "--quiet"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CliResult json = runCli({"info", mrm.string(), "--json"});
    REQUIRE(json.exitCode == 0);
    CHECK(nlohmann::json::parse(json.out)["name"] == "spot\x1b[31m\tred.obj"); // JSON escapes it itself
    CliResult text = runCli({"info", mrm.string()});
    REQUIRE(text.exitCode == 0);
    CHECK(text.out.find('\x1b') == std::string::npos);
    CHECK(text.out.find('\t') == std::string::npos);
    CHECK(text.out.find("spot\\x1b[31m\\tred.obj") != std::string::npos);
}

TEST_CASE("encodeStatsSayWhenAndWhyTheInputIsItsOwnBaseComplex") {
    // A cube of 12 triangles has fewer faces than any tiled base complex of it: one level.
    const fs::path cube = tempDir() / "cube12.obj";
    {
        std::ofstream f(cube);
        f << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
             "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\n"
             "f 4 1 5\nf 4 5 8\n";
    }
    const fs::path mrm = tempDir() / "cube12.mrm", stats = tempDir() / "cube12.json";
    CliResult r = runCli({"encode", cube.string(), mrm.string(), "--stats", stats.string()});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.err.find("its own base complex") != std::string::npos);
    const nlohmann::json s = readJsonFile(stats);
    CHECK(s["used_trivial_base"] == true);
    CHECK_FALSE(s["fallback_reason"].get<std::string>().empty());
    CHECK(s["level"] == 0);
    CHECK(s["base_faces"] == 12);

    // A real multiresolution file says the opposite, with the error of every level it tried.
    Encoded e = encode(sample("spot.obj"), "1%", "0.7%", "notTrivial");
    CHECK(e.stats["used_trivial_base"] == false);
    CHECK_FALSE(e.stats.contains("fallback_reason"));
    const auto levels = e.stats["error_per_level"].get<std::vector<double>>();
    REQUIRE(levels.size() == e.stats["level"].get<std::size_t>() + 1);
    CHECK(levels.back() == e.stats["eps1"].get<double>());
    CHECK(levels.back() <= e.stats["eps1_requested"].get<double>());
}
