// Helpers of the glTF and Draco reader tests: file bytes, small glTF documents built in
// memory with base64 data: buffers, and geometric properties of the result.
#pragma once

#include "convert/MeshIO.h"
#include "mesh/TriangleMesh.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace mrmesh::test {

inline std::vector<std::uint8_t> fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The JSON of a .glb (its first chunk) or of a .gltf.
inline nlohmann::json gltfJson(const std::string& path) {
    const std::vector<std::uint8_t> bytes = fileBytes(path);
    REQUIRE(bytes.size() >= 20);
    if (std::memcmp(bytes.data(), "glTF", 4) != 0) return nlohmann::json::parse(bytes.begin(), bytes.end());
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    REQUIRE(20 + std::size_t(length) <= bytes.size());
    return nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + length);
}

// The Draco bitstreams of a .glb's KHR_draco_mesh_compression primitives, one per mesh: what
// draco_decoder reads as a .drc file.
inline std::vector<std::vector<std::uint8_t>> dracoBitstreams(const std::string& glb) {
    const std::vector<std::uint8_t> bytes = fileBytes(glb);
    REQUIRE(bytes.size() >= 28);
    std::uint32_t jsonLength = 0, binLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    const std::size_t bin = 20 + std::size_t(jsonLength) + 8;
    REQUIRE(bin <= bytes.size());
    std::memcpy(&binLength, bytes.data() + bin - 8, 4);
    REQUIRE(bin + binLength <= bytes.size());
    const nlohmann::json doc = gltfJson(glb);
    std::vector<std::vector<std::uint8_t>> out;
    for (const nlohmann::json& mesh : doc["meshes"]) {
        const int view = mesh["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"];
        const std::size_t offset = doc["bufferViews"][view].value("byteOffset", 0);
        const std::size_t length = doc["bufferViews"][view]["byteLength"];
        REQUIRE(offset + length <= binLength);
        out.emplace_back(bytes.begin() + std::ptrdiff_t(bin + offset),
                         bytes.begin() + std::ptrdiff_t(bin + offset + length));
    }
    return out;
}

inline void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    REQUIRE(out.good());
}

inline std::vector<std::uint8_t> stringBytes(const std::string& s) {
    return {s.begin(), s.end()};
}

inline std::string base64(const std::vector<std::uint8_t>& data) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < data.size(); i += 3) {
        std::uint32_t n = std::uint32_t(data[i]) << 16;
        if (i + 1 < data.size()) n |= std::uint32_t(data[i + 1]) << 8;
        if (i + 2 < data.size()) n |= data[i + 2];
        out += digits[(n >> 18) & 63];
        out += digits[(n >> 12) & 63];
        out += i + 1 < data.size() ? digits[(n >> 6) & 63] : '=';
        out += i + 2 < data.size() ? digits[n & 63] : '=';
    }
    return out;
}

inline std::string dataUri(const std::vector<std::uint8_t>& data) {
    return "data:application/octet-stream;base64," + base64(data);
}

// A glTF document with one buffer holding float positions followed by uint32 indices, one
// mesh of one primitive, and one node per entry of `nodes` (each gets "mesh": 0 unless it
// already says otherwise). Tests edit the returned JSON to make it hostile.
struct GltfBuilder {
    std::vector<Vec3> positions;
    std::vector<std::uint32_t> indices; // empty: non-indexed primitive
    int mode = 4;
    std::vector<nlohmann::json> nodes{nlohmann::json::object()};

    nlohmann::json build() const {
        std::vector<std::uint8_t> buffer;
        for (const Vec3& p : positions)
            for (int k = 0; k < 3; ++k) append(buffer, float(p[k]));
        const std::size_t positionBytes = buffer.size();
        for (std::uint32_t i : indices) append(buffer, i);

        nlohmann::json doc;
        doc["asset"] = {{"version", "2.0"}};
        doc["buffers"] = {{{"byteLength", buffer.size()}, {"uri", dataUri(buffer)}}};
        doc["bufferViews"] = {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positionBytes}}};
        doc["accessors"] = {
            {{"bufferView", 0}, {"componentType", 5126}, {"count", positions.size()}, {"type", "VEC3"}}};
        nlohmann::json primitive = {{"attributes", {{"POSITION", 0}}}, {"mode", mode}};
        if (!indices.empty()) {
            doc["bufferViews"].push_back(
                {{"buffer", 0}, {"byteOffset", positionBytes}, {"byteLength", indices.size() * 4}});
            doc["accessors"].push_back(
                {{"bufferView", 1}, {"componentType", 5125}, {"count", indices.size()}, {"type", "SCALAR"}});
            primitive["indices"] = 1;
        }
        doc["meshes"] = {{{"primitives", {primitive}}}};
        nlohmann::json sceneNodes = nlohmann::json::array();
        doc["nodes"] = nlohmann::json::array();
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            nlohmann::json node = nodes[i];
            if (!node.contains("mesh") && !node.contains("children")) node["mesh"] = 0;
            doc["nodes"].push_back(node);
            sceneNodes.push_back(i);
        }
        doc["scenes"] = {{{"nodes", sceneNodes}}};
        doc["scene"] = 0;
        return doc;
    }

    template <typename T> static void append(std::vector<std::uint8_t>& out, T v) {
        std::uint8_t b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        out.insert(out.end(), b, b + sizeof(T));
    }
};

inline ImportedMesh readGltfJson(const nlohmann::json& doc, const std::string& baseDir = "") {
    return readGltf(stringBytes(doc.dump()), "test.gltf", baseDir);
}

// An axis-aligned unit cube [0,1]^3 with outward triangles.
inline GltfBuilder cubeBuilder() {
    GltfBuilder b;
    for (int i = 0; i < 8; ++i)
        b.positions.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
    b.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return b;
}

// Positive for a closed surface whose triangles face outward.
inline double signedVolume(const TriangleMesh& m) {
    double v = 0;
    for (const Triangle& t : m.triangles)
        v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]])) / 6.0;
    return v;
}

} // namespace mrmesh::test
