// The WebAssembly decoder (issue 6): node's test runner runs web/test on the build of
// scripts/build-wasm.sh, the JS wrapper against the CLI (wrapper.test.mjs) and the three.js
// example streaming an .mrm in Debian's headless Chromium (stream.test.mjs). The tests skip
// when node, web/node_modules (scripts/setup.sh), the wasm build or chromium is missing.
#include "support/SharedMeshes.h"
#include "support/TestFiles.h"

#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace mrmesh::test;

namespace {

// An executable of that name on PATH, or "".
std::string onPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const fs::path candidate = fs::path(dir) / name;
        if (!dir.empty() && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
    return "";
}

fs::path wasmDir() {
    const char* dir = std::getenv("MRMESH_WASM_DIR");
    return dir && *dir ? fs::path(dir) : sourceDir() / "build-wasm";
}

// The node binary, or "" after printing MRMESH_SKIPPED when something the tests need is missing.
std::string requireWebTools(bool needChromium) {
    const std::string node = onPath("node");
    if (node.empty()) {
        MESSAGE("MRMESH_SKIPPED: node is not on PATH");
        return "";
    }
    for (const char* m : {"three", "playwright-core"}) {
        const fs::path p = sourceDir() / "web" / "node_modules" / m / "package.json";
        if (!fs::exists(p)) {
            MESSAGE("MRMESH_SKIPPED: "
                    << p.parent_path().string()
                    << " is missing; run `npm ci --ignore-scripts` in web/ (scripts/setup.sh does)");
            return "";
        }
    }
    for (const char* f : {"mrmesh_decoder.js", "mrmesh_decoder.wasm"}) {
        if (!fs::exists(wasmDir() / f)) {
            MESSAGE("MRMESH_SKIPPED: " << (wasmDir() / f).string()
                                       << " is missing; run scripts/build-wasm.sh");
            return "";
        }
    }
    if (needChromium && !fs::exists("/usr/bin/chromium")) {
        MESSAGE("MRMESH_SKIPPED: /usr/bin/chromium is missing (Debian's chromium package)");
        return "";
    }
    return node;
}

// Runs `node --test web/test/SCRIPT` and checks that it ran tests and all passed.
void runNodeTest(const std::string& node, const std::string& script) {
    const fs::path dir = scratchDir("wasm");
    const fs::path out = dir / (script + ".out");
    const std::string cmd = "MRMESH_CLI=" + shellQuote(cliPath()) +
                            " MRMESH_WASM_DIR=" + shellQuote(wasmDir().string()) + " " + shellQuote(node) +
                            " --test " + shellQuote((sourceDir() / "web" / "test" / script).string()) +
                            " > " + shellQuote(out.string()) + " 2>&1";
    const int status = std::system(cmd.c_str());
    const std::string output = readText(out);
    INFO("command: " << cmd);
    INFO("output:\n" << output);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    std::smatch pass, fail;
    REQUIRE(std::regex_search(output, pass, std::regex("# pass (\\d+)")));
    REQUIRE(std::regex_search(output, fail, std::regex("# fail (\\d+)")));
    CHECK(std::stoi(pass[1]) > 0);
    CHECK(std::stoi(fail[1]) == 0);
}

} // namespace

TEST_CASE("wasm: the JS wrapper decodes data/spot.obj's .mrm as the CLI does (node)" *
          doctest::test_suite("js")) {
    const std::string node = requireWebTools(false);
    if (node.empty()) return;
    runNodeTest(node, "wrapper.test.mjs");
}

TEST_CASE("wasm: the three.js example refines a streamed .mrm checkpoint by checkpoint (Chromium)" *
          doctest::test_suite("js")) {
    const std::string node = requireWebTools(true);
    if (node.empty()) return;
    runNodeTest(node, "stream.test.mjs");
}
