// Hostile and damaged glTF, GLB and Draco input: every case must either read or throw
// mrmesh::Error, never crash, hang or allocate without bound (also run under ASan/UBSan).
#include "GltfTestSupport.h"
#include "convert/MeshIO.h"
#include "mesh/Error.h"
#include "support/SharedMeshes.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <functional>

using namespace mrmesh;
using mrmesh::test::GltfBuilder;

namespace {

ErrorKind errorKindOf(const std::function<void()>& read) {
    try {
        read();
    } catch (const Error& e) {
        return e.kind();
    }
    FAIL("expected mrmesh::Error");
    return ErrorKind::Usage;
}

ErrorKind gltfErrorKind(const nlohmann::json& doc) {
    return errorKindOf([&] { test::readGltfJson(doc); });
}

ErrorKind glbErrorKind(const std::vector<std::uint8_t>& bytes) {
    return errorKindOf([&] { readGlb(bytes, "test.glb", ""); });
}

// Reading damaged input may succeed; if it does, the mesh must be usable.
void readOrRefuse(const std::function<ImportedMesh()>& read) {
    try {
        ImportedMesh m = read();
        for (const Triangle& t : m.mesh.triangles)
            for (VertexId v : t) REQUIRE(v < m.mesh.positions.size());
    } catch (const Error&) {
    } catch (const std::exception& e) {
        FAIL("a non-mrmesh exception escaped: " << e.what());
    }
}

// A deterministic stream of byte positions and xor masks.
struct Flips {
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    std::uint64_t next() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return state >> 33;
    }
};

void forEachFlip(const std::vector<std::uint8_t>& original, int count,
                 const std::function<void(const std::vector<std::uint8_t>&)>& use) {
    Flips flips;
    for (int i = 0; i < count; ++i) {
        std::vector<std::uint8_t> bytes = original;
        const std::uint64_t pos = flips.next() % bytes.size();
        const auto mask = std::uint8_t(1 + flips.next() % 255);
        bytes[pos] ^= mask;
        CAPTURE(pos);
        CAPTURE(int(mask));
        use(bytes);
    }
}

std::vector<std::uint8_t> boxGlb() {
    std::string path = test::requireSharedMesh("gltf_Box.glb");
    return path.empty() ? std::vector<std::uint8_t>{} : test::fileBytes(path);
}

void putU32(std::vector<std::uint8_t>& bytes, std::size_t offset, std::uint32_t v) {
    std::memcpy(bytes.data() + offset, &v, 4);
}

std::uint32_t getU32(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + offset, 4);
    return v;
}

// Box_draco's JSON with its .bin embedded as a data: URI, so tests can damage either.
std::optional<nlohmann::json> embeddedDracoBox(const std::vector<std::uint8_t>* replacementBin = nullptr) {
    std::string gltf = test::requireSharedMesh("gltf_Box_draco/Box.gltf");
    std::string bin = test::requireSharedMesh("gltf_Box_draco/Box.bin");
    if (gltf.empty() || bin.empty()) return std::nullopt;
    nlohmann::json doc = nlohmann::json::parse(test::fileBytes(gltf));
    doc["buffers"][0]["uri"] = test::dataUri(replacementBin ? *replacementBin : test::fileBytes(bin));
    return doc;
}

} // namespace

TEST_CASE("gltfReaderRejectsAccessorCountBeyondBufferView") {
    nlohmann::json doc = test::cubeBuilder().build();
    doc["accessors"][0]["count"] = 9;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    doc["accessors"][0]["count"] = 8;
    doc["accessors"][0]["byteOffset"] = 4;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
}

TEST_CASE("gltfReaderRejectsAbsurdCountsWithoutAllocating") {
    for (std::uint64_t count : {std::uint64_t(4000000000u), std::uint64_t(1) << 62, ~std::uint64_t(0)}) {
        CAPTURE(count);
        nlohmann::json doc = test::cubeBuilder().build();
        doc["accessors"][0]["count"] = count;
        CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
        doc = test::cubeBuilder().build();
        doc["accessors"][1]["count"] = count;
        CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
        doc = test::cubeBuilder().build();
        doc["bufferViews"][0]["byteLength"] = count;
        CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    }
}

TEST_CASE("gltfReaderRejectsIndexOutOfRange") {
    GltfBuilder b = test::cubeBuilder();
    b.indices[7] = 8;
    CHECK(gltfErrorKind(b.build()) == ErrorKind::Parse);
}

TEST_CASE("gltfReaderRejectsBufferViewOutsideBuffer") {
    nlohmann::json doc = test::cubeBuilder().build();
    doc["bufferViews"][0]["byteOffset"] = 1000;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    doc = test::cubeBuilder().build();
    doc["bufferViews"][0]["buffer"] = 3;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    doc = test::cubeBuilder().build();
    doc["accessors"][0]["bufferView"] = 7;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
}

TEST_CASE("gltfReaderRejectsMalformedAccessorTypes") {
    nlohmann::json doc = test::cubeBuilder().build();
    doc["accessors"][0]["componentType"] = 5123;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    doc = test::cubeBuilder().build();
    doc["accessors"][0]["type"] = "VEC2";
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    doc = test::cubeBuilder().build();
    doc["accessors"][1]["componentType"] = 5126;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    doc = test::cubeBuilder().build();
    doc["bufferViews"][0]["byteStride"] = 4; // smaller than a VEC3 of floats
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    doc = test::cubeBuilder().build();
    doc["accessors"][0].erase("bufferView");
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
}

TEST_CASE("gltfReaderRejectsBadSparseAccessor") {
    nlohmann::json doc = test::cubeBuilder().build();
    // The indices bufferView holds uint32 values 0..7 of which index 7 exists, but a sparse
    // count above the accessor count or values beyond the view cannot be honoured.
    doc["accessors"][0]["sparse"] = {{"count", 9},
                                     {"indices", {{"bufferView", 1}, {"componentType", 5125}}},
                                     {"values", {{"bufferView", 0}}}};
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    doc["accessors"][0]["sparse"]["count"] = 8;
    doc["accessors"][0]["sparse"]["values"]["byteOffset"] = 90;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
}

TEST_CASE("gltfReaderRejectsBrokenNodeHierarchy") {
    GltfBuilder b = test::cubeBuilder();
    b.nodes = {{{"children", {1}}}, {{"children", {0}}, {"mesh", 0}}};
    CHECK(gltfErrorKind(b.build()) == ErrorKind::Parse); // a cycle through the scene root

    b.nodes = {{{"children", {0}}, {"mesh", 0}}};
    CHECK(gltfErrorKind(b.build()) == ErrorKind::Parse); // its own child

    b.nodes = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
    nlohmann::json doc = b.build();
    doc["scenes"][0]["nodes"] = {0, 1};
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse); // two parents

    b.nodes = {{{"children", {5}}}};
    CHECK(gltfErrorKind(b.build()) == ErrorKind::Parse);

    b.nodes = {{{"mesh", 4}}};
    CHECK(gltfErrorKind(b.build()) == ErrorKind::Parse);

    doc = test::cubeBuilder().build();
    doc["scene"] = 3;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    doc["scene"] = 0;
    doc["scenes"][0]["nodes"] = {0, 0};
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
}

TEST_CASE("gltfReaderRejectsMalformedNodeTransforms") {
    GltfBuilder b = test::cubeBuilder();
    b.nodes = {{{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0}}}};
    CHECK(gltfErrorKind(b.build()) == ErrorKind::Parse);
    b.nodes = {{{"rotation", {0, 0, 0, 0}}}};
    CHECK(gltfErrorKind(b.build()) == ErrorKind::Parse);
    b.nodes = {{{"translation", {1, 2}}}};
    CHECK(gltfErrorKind(b.build()) == ErrorKind::Parse);
}

TEST_CASE("gltfReaderRejectsDeeplyNestedJson") {
    nlohmann::json doc = test::cubeBuilder().build();
    std::string text = doc.dump();
    const std::size_t depth = 200000;
    text.insert(text.size() - 1, ",\"extras\":" + std::string(depth, '[') + std::string(depth, ']'));
    CHECK(errorKindOf([&] { readGltf(test::stringBytes(text), "deep.gltf", ""); }) == ErrorKind::Parse);
}

TEST_CASE("gltfReaderRejectsInvalidJson") {
    for (const char* text : {"", "{", "[1, 2, 3]", "{\"asset\": 1, \"buffers\": [{}]}", "\xff\xfe"}) {
        CAPTURE(text);
        CHECK(errorKindOf([&] { readGltf(test::stringBytes(text), "bad.gltf", ""); }) == ErrorKind::Parse);
    }
}

TEST_CASE("gltfReaderReportsMissingBinAsIoError") {
    nlohmann::json doc = test::cubeBuilder().build();
    doc["buffers"][0]["uri"] = "missing.bin";
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mrmesh-gltf-missing-bin";
    std::filesystem::create_directories(dir);
    CHECK(errorKindOf([&] { test::readGltfJson(doc, dir.string()); }) == ErrorKind::Io);
}

TEST_CASE("gltfReaderRejectsBadDracoExtension") {
    auto box = embeddedDracoBox();
    if (!box) return;
    CHECK(test::readGltfJson(*box).facesRead == 12); // the embedded copy itself is fine

    nlohmann::json doc = *box;
    auto& ext = doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"];
    ext["attributes"]["POSITION"] = 99;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    ext["attributes"]["POSITION"] = 1;
    ext["bufferView"] = 42;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    ext["bufferView"] = "zero";
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"] = 5;
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
}

TEST_CASE("glbReaderRejectsDamagedContainer") {
    std::vector<std::uint8_t> box = boxGlb();
    if (box.empty()) return;
    CHECK(glbErrorKind({box.begin(), box.begin() + 11}) == ErrorKind::Parse); // truncated header

    std::vector<std::uint8_t> bad = box;
    bad[0] = 'x';
    CHECK(glbErrorKind(bad) == ErrorKind::Parse);

    bad = box;
    putU32(bad, 4, 1);
    CHECK(glbErrorKind(bad) == ErrorKind::Parse);

    bad = box;
    putU32(bad, 8, std::uint32_t(box.size() + 4));
    CHECK(glbErrorKind(bad) == ErrorKind::Parse);

    bad = box;
    putU32(bad, 12, std::uint32_t(box.size()));
    CHECK(glbErrorKind(bad) == ErrorKind::Parse);

    // A BIN chunk declared up to 8 bytes too long still ends inside the file's length
    // field's range when the 8-byte chunk header is forgotten.
    const std::size_t binHeader = 20 + getU32(box, 12);
    for (std::uint32_t extra : {4u, 8u, 12u}) {
        bad = box;
        putU32(bad, binHeader, getU32(box, binHeader) + extra);
        CHECK(glbErrorKind(bad) == ErrorKind::Parse);
    }

    bad = box;
    putU32(bad, binHeader + 4, 0x12345678);
    CHECK(glbErrorKind(bad) == ErrorKind::Parse);
}

TEST_CASE("glbReaderSurvivesEveryTruncation") {
    std::vector<std::uint8_t> box = boxGlb();
    if (box.empty()) return;
    for (std::size_t n = 0; n < box.size(); ++n) {
        CAPTURE(n);
        std::vector<std::uint8_t> prefix(box.begin(), box.begin() + std::ptrdiff_t(n));
        // The GLB length field covers the whole file, so every proper prefix is refused.
        CHECK(glbErrorKind(prefix) == ErrorKind::Parse);
    }
}

TEST_CASE("glbReaderSurvivesByteFlips") {
    std::vector<std::uint8_t> box = boxGlb();
    if (box.empty()) return;
    forEachFlip(box, 600, [](const std::vector<std::uint8_t>& bytes) {
        readOrRefuse([&] { return readGlb(bytes, "flipped.glb", ""); });
    });
}

TEST_CASE("gltfReaderSurvivesByteFlipsOfJsonText") {
    std::string path = test::requireSharedMesh("gltf_Box_draco/Box.gltf");
    if (path.empty()) return;
    std::vector<std::uint8_t> text = test::fileBytes(path);
    const std::string dir = std::filesystem::path(path).parent_path().string();
    forEachFlip(text, 400, [&](const std::vector<std::uint8_t>& bytes) {
        readOrRefuse([&] { return readGltf(bytes, "flipped.gltf", dir); });
    });
    for (std::size_t n = 0; n < text.size(); n += 7) {
        std::vector<std::uint8_t> prefix(text.begin(), text.begin() + std::ptrdiff_t(n));
        readOrRefuse([&] { return readGltf(prefix, "truncated.gltf", dir); });
    }
}

TEST_CASE("gltfReaderSurvivesDamagedDracoBuffer") {
    std::string bin = test::requireSharedMesh("gltf_Box_draco/Box.bin");
    if (bin.empty()) return;
    std::vector<std::uint8_t> original = test::fileBytes(bin);
    forEachFlip(original, 400, [&](const std::vector<std::uint8_t>& bytes) {
        auto doc = embeddedDracoBox(&bytes);
        REQUIRE(doc);
        readOrRefuse([&] { return test::readGltfJson(*doc); });
    });
}

TEST_CASE("drcReaderSurvivesEveryTruncation") {
    std::string path = test::requireSharedMesh("drc_cube_att.drc");
    if (path.empty()) return;
    std::vector<std::uint8_t> cube = test::fileBytes(path);
    for (std::size_t n = 0; n < cube.size(); ++n) {
        CAPTURE(n);
        std::vector<std::uint8_t> prefix(cube.begin(), cube.begin() + std::ptrdiff_t(n));
        readOrRefuse([&] { return readDrc(prefix, "truncated.drc"); });
    }
}

TEST_CASE("drcReaderSurvivesByteFlips") {
    for (const char* name : {"drc_cube_att.drc", "drc_cube_att.obj.edgebreaker.cl10.2.2.drc"}) {
        std::string path = test::requireSharedMesh(name);
        if (path.empty()) return;
        CAPTURE(name);
        forEachFlip(test::fileBytes(path), 400, [](const std::vector<std::uint8_t>& bytes) {
            readOrRefuse([&] { return readDrc(bytes, "flipped.drc"); });
        });
    }
}

TEST_CASE("gltfReaderRefusesRequiredGeometryCompressionItCannotDecode") {
    nlohmann::json doc = test::cubeBuilder().build();
    doc["extensionsUsed"] = {"EXT_meshopt_compression"};
    doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    CHECK(gltfErrorKind(doc) == ErrorKind::Parse);
    // Required extensions that do not touch geometry are harmless.
    doc["extensionsUsed"] = {"KHR_materials_unlit"};
    doc["extensionsRequired"] = {"KHR_materials_unlit"};
    CHECK(test::readGltfJson(doc).facesRead == 12);
}

TEST_CASE("gltfReaderRefusesBufferMemoryAmplification") {
    // Many buffers over one BIN chunk would each get a copy of it.
    std::vector<std::uint8_t> box = boxGlb();
    if (box.empty()) return;
    const std::uint32_t jsonLength = getU32(box, 12);
    nlohmann::json doc = nlohmann::json::parse(box.begin() + 20, box.begin() + 20 + jsonLength);
    doc["buffers"].push_back(doc["buffers"][0]);
    std::string json = doc.dump();
    while (json.size() % 4) json += ' ';
    std::vector<std::uint8_t> glb(box.begin(), box.begin() + 12);
    for (std::uint32_t v : {std::uint32_t(json.size()), 0x4E4F534Au}) {
        glb.resize(glb.size() + 4);
        putU32(glb, glb.size() - 4, v);
    }
    glb.insert(glb.end(), json.begin(), json.end());
    glb.insert(glb.end(), box.begin() + 20 + jsonLength, box.end());
    putU32(glb, 8, std::uint32_t(glb.size()));
    CHECK(glbErrorKind(glb) == ErrorKind::Parse);

    // Declared sizes beyond what any reader accepts, spread over several buffers.
    nlohmann::json gltf = test::cubeBuilder().build();
    for (int i = 0; i < 3; ++i)
        gltf["buffers"].push_back({{"byteLength", kMaxMeshFileBytes / 2}, {"uri", "huge.bin"}});
    CHECK(gltfErrorKind(gltf) == ErrorKind::Parse);
}
