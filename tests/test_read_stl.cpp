#include "convert/MeshIO.h"
#include "support/ReaderTestUtil.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <array>

using namespace mrmesh;
using namespace mrmesh::test;

namespace {

using Facet = std::array<Vec3, 3>;

std::vector<std::uint8_t> binaryStl(const std::string& header80, const std::vector<Facet>& facets) {
    BinaryBuilder b(false);
    std::string header = header80;
    header.resize(80, ' ');
    b.text(header).put(std::uint32_t(facets.size()));
    for (const Facet& f : facets) {
        for (int k = 0; k < 3; ++k) b.put(float(0));
        for (const Vec3& p : f)
            for (int k = 0; k < 3; ++k) b.put(float(p[k]));
        b.put(std::uint16_t(0));
    }
    return b.bytes;
}

const std::vector<Facet> kTwoFacets = {Facet{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}},
                                       Facet{Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}}};

void checkSoup(const ImportedMesh& m, const std::vector<Facet>& facets) {
    REQUIRE(m.mesh.triangles.size() == facets.size());
    CHECK(m.facesRead == facets.size());
    CHECK(m.verticesRead == 3 * facets.size());
    REQUIRE(m.mesh.positions.size() == 3 * facets.size());
    for (std::size_t f = 0; f < facets.size(); ++f)
        for (int c = 0; c < 3; ++c) {
            VertexId v = m.mesh.triangles[f][std::size_t(c)];
            CHECK(v == 3 * f + std::size_t(c)); // soup: nothing welded
            CHECK(m.mesh.positions[v] == facets[f][std::size_t(c)]);
        }
}

} // namespace

TEST_CASE("stlReaderTreatsBinaryFileStartingWithSolidAsBinary") {
    auto bytes = binaryStl("solid but actually binary", kTwoFacets);
    ImportedMesh m = readStl(bytes, "t.stl");
    CHECK(m.format == "stl binary");
    checkSoup(m, kTwoFacets);
}

TEST_CASE("stlReaderReadsAsciiSolidsAsUnweldedSoup") {
    std::string text = "solid two\n"
                       "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
                       "      vertex 0 1 0\n    endloop\n  endfacet\n"
                       "endsolid two\n"
                       "SOLID second\n"
                       "  FACET NORMAL 0 0 1\n    OUTER LOOP\n      VERTEX 1 0 0\n      VERTEX 1 1 0\n"
                       "      VERTEX 0 1 0\n    ENDLOOP\n  ENDFACET\n"
                       "ENDSOLID second\n";
    auto bytes = bytesOf(text);
    ImportedMesh m = readStl(bytes, "t.stl");
    CHECK(m.format == "stl ascii");
    checkSoup(m, kTwoFacets);
}

TEST_CASE("stlReaderRejectsTruncatedBinaryWithByteOffset") {
    auto bytes = binaryStl("binary", kTwoFacets);
    bytes.resize(bytes.size() - 7);
    std::string msg = parseErrorMessage([&] { readStl(bytes, "t.stl"); }, "t.stl");
    CHECK_MESSAGE(msg.find("byte " + std::to_string(bytes.size())) != std::string::npos, msg);
}

TEST_CASE("stlReaderReportsTruncatedBinaryWhoseHeaderSaysSolidAsBinary") {
    auto bytes = binaryStl("solid but binary", kTwoFacets);
    bytes.resize(bytes.size() - 20);
    std::string msg = parseErrorMessage([&] { readStl(bytes, "t.stl"); }, "t.stl");
    CHECK_MESSAGE(msg.find("truncated binary STL") != std::string::npos, msg);
}

TEST_CASE("stlReaderRejectsHugeFacetCountInShortFile") {
    auto bytes = binaryStl("binary", kTwoFacets);
    for (int i = 0; i < 4; ++i) bytes[80 + std::size_t(i)] = 0xff;
    parseErrorMessage([&] { readStl(bytes, "t.stl"); }, "t.stl");
}

TEST_CASE("stlReaderRejectsMalformedAsciiWithLine") {
    auto bytes = bytesOf("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"
                         "endfacet\nendsolid x\n");
    std::string msg = parseErrorMessage([&] { readStl(bytes, "t.stl"); }, "t.stl");
    CHECK_MESSAGE(msg.find("line 6") != std::string::npos, msg);
    auto missingEnd = bytesOf("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                              "vertex 0 1 0\nendloop\nendfacet\n");
    parseErrorMessage([&] { readStl(missingEnd, "t.stl"); }, "t.stl");
    auto tooShort = bytesOf("hello");
    parseErrorMessage([&] { readStl(tooShort, "t.stl"); }, "t.stl");
}

TEST_CASE("stlReaderReadsSharedBinaryAndAsciiFiles") {
    struct Case {
        const char* file;
        std::uint64_t facets;
        const char* format;
    };
    // Facet counts from ../shared/meshes/README.md.
    for (Case c : {Case{"featuretype.stl", 3476, "stl binary"}, Case{"tray_bottom.stl", 4520, "stl ascii"},
                   Case{"soup.stl", 100, "stl binary"}}) {
        CAPTURE(c.file);
        std::string path = requireSharedMesh(c.file);
        if (path.empty()) return;
        ImportedMesh m = readMeshFile(path);
        CHECK(m.format == c.format);
        CHECK(m.facesRead == c.facets);
        CHECK(m.mesh.triangles.size() == c.facets);
        CHECK(m.verticesRead == 3 * c.facets);
        CHECK(m.mesh.positions.size() == 3 * c.facets);
        CHECK(indicesInRange(m));
    }
}
