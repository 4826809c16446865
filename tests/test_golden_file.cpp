// spec/FORMAT.md §17.3: a complete version 2 file and its decoded output, committed as bytes
// and text, so that an outside decoder can check itself against both and a change of the
// format cannot pass unnoticed. The file is the hand-built octahedron of tests/support (every
// chunk type, an empty segment, int32 extremes, two levels); its output is the uniform mesh
// K² with positions in C's %a notation, which is exact.
//
// MRMESH_WRITE_GOLDEN=DIR writes both files to DIR instead of comparing: that is how they were
// made, and how a new format version remakes them (with its version log entry).
#include "codec/decode/Decoder.h"
#include "format/MrmReader.h"
#include "support/MrmFixtures.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

using namespace mrmesh;

namespace {

const std::string kGoldenDir = std::string(MRMESH_SOURCE_DIR) + "/tests/data/golden";

std::string decodedText(const std::vector<std::uint8_t>& bytes) {
    format::MrmFile file;
    const format::Status read = format::readMrm(bytes.data(), bytes.size(), file);
    REQUIRE_MESSAGE(read.ok(), read.message);
    decode::LodDecoder decoder;
    decode::LodRequest request;
    request.mode = decode::LodMode::Level;
    request.level = file.header.levels;
    decode::DecodeOptions options;
    options.adaptive = false;
    const format::Status s = decoder.prepare(file, request, options);
    REQUIRE_MESSAGE(s.ok(), s.message);
    std::vector<double> positions(3 * decoder.vertexCount());
    std::vector<std::uint32_t> indices(3 * decoder.triangleCount());
    decoder.writePositions(positions.data());
    decoder.writeIndices(indices.data());
    std::string text = "# spec/FORMAT.md 17.3: octahedron.mrm decoded at uniform level " +
                       std::to_string(file.header.levels) + ", error bound " +
                       std::to_string(decoder.errorBound()) + "\n";
    char line[160];
    for (std::size_t v = 0; v < positions.size(); v += 3) {
        std::snprintf(line, sizeof line, "v %a %a %a\n", positions[v], positions[v + 1], positions[v + 2]);
        text += line;
    }
    for (std::size_t t = 0; t < indices.size(); t += 3) {
        std::snprintf(line, sizeof line, "f %u %u %u\n", indices[t], indices[t + 1], indices[t + 2]);
        text += line;
    }
    return text;
}

std::vector<std::uint8_t> readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

} // namespace

TEST_CASE("goldenFileIsWhatTheWriterWritesAndDecodesToItsListedOutput") {
    const std::vector<std::uint8_t> written = test::writeOrFail(test::octahedronFile());
    if (const char* dir = std::getenv("MRMESH_WRITE_GOLDEN")) {
        std::ofstream(std::string(dir) + "/octahedron.mrm", std::ios::binary)
            .write(reinterpret_cast<const char*>(written.data()), std::streamsize(written.size()));
        std::ofstream(std::string(dir) + "/octahedron-level2.txt") << decodedText(written);
        MESSAGE("golden files written to " << dir);
        return;
    }
    const std::vector<std::uint8_t> golden = readFile(kGoldenDir + "/octahedron.mrm");
    REQUIRE(!golden.empty());
    CHECK(golden == written);
    const std::vector<std::uint8_t> expected = readFile(kGoldenDir + "/octahedron-level2.txt");
    CHECK(decodedText(golden) == std::string(expected.begin(), expected.end()));
}
