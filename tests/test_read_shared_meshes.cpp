// Reads every OBJ, PLY, OFF and STL file listed in ../shared/meshes/README.md and compares the
// counts as stored with the README's independent counts.
#include "convert/MeshIO.h"
#include "support/ReaderTestUtil.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace mrmesh;
using namespace mrmesh::test;

namespace {

struct ReadmeRow {
    std::string file, format;
    std::uint64_t vertices = 0, faces = 0;
};

std::vector<std::string> splitCells(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '|')) {
        std::size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
        cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    return cells;
}

// Rows of the main table: "| file | source | licence | format, size | V | F | ...".
std::vector<ReadmeRow> readmeRows(const std::string& readme) {
    std::vector<ReadmeRow> rows;
    std::ifstream in(readme);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> c = splitCells(line);
        if (c.size() < 7 || c[1].find('.') == std::string::npos) continue;
        const std::string& format = c[4];
        if (format.rfind("OBJ", 0) != 0 && format.rfind("PLY", 0) != 0 && format.rfind("OFF", 0) != 0 &&
            format.rfind("STL", 0) != 0)
            continue;
        try {
            rows.push_back({c[1], format, std::stoull(c[5]), std::stoull(c[6])});
        } catch (const std::exception&) {
        }
    }
    return rows;
}

} // namespace

TEST_CASE("readersMatchReadmeCountsForAllSharedPlainMeshes") {
    std::string readme = requireSharedMesh("README.md");
    if (readme.empty()) return;
    std::vector<ReadmeRow> rows = readmeRows(readme);
    CHECK(rows.size() >= 30);
    for (const ReadmeRow& row : rows) {
        CAPTURE(row.file);
        std::string path = requireSharedMesh(row.file);
        if (path.empty()) continue;
        ImportedMesh m = readMeshFile(path);
        CHECK(indicesInRange(m));
        CHECK(m.facesRead == row.faces);
        if (row.format.rfind("STL", 0) == 0) {
            // The README counts STL vertices after welding; the reader returns the soup.
            CHECK(m.verticesRead == 3 * row.faces);
        } else {
            CHECK(m.verticesRead == row.vertices);
            CHECK(m.mesh.positions.size() == row.vertices);
        }
    }
}
