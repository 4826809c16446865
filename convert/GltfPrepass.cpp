#include "convert/GltfPrepass.h"
#include "convert/MeshIO.h"
#include "mesh/Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <optional>

namespace mrmesh {

namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67; // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;
constexpr std::uint64_t kGlbHeaderBytes = 12;
constexpr std::uint64_t kChunkHeaderBytes = 8;
// glTF documents nest about 6 levels; extras written by tools add a few more.
constexpr int kMaxJsonDepth = 64;
constexpr std::uint64_t kMaxBufferBytes = kMaxMeshFileBytes;

std::uint32_t readU32(const std::uint8_t* p) {
    // GLB is little-endian like every platform mrmesh targets.
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    std::uint8_t b[4];
    std::memcpy(b, &v, 4);
    out.insert(out.end(), b, b + 4);
}

// tinygltf converts "extras" and "extensions" recursively, so a deeply nested value would
// overflow its stack.
void checkJsonNesting(std::span<const std::uint8_t> json, std::uint64_t fileOffset, const std::string& name) {
    int depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < json.size(); ++i) {
        const std::uint8_t c = json[i];
        if (inString) {
            if (c == '\\')
                ++i; // the escaped character cannot end the string
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth)
                throwParseErrorAtByte(name, fileOffset + i,
                                      "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        } else if (c == ']' || c == '}') {
            --depth; // unbalanced brackets are the JSON parser's to report
        }
    }
}

// tinygltf allocates every buffer at its declared byteLength (it then insists the data has
// exactly that size), and in a GLB copies the BIN chunk into every buffer without a uri. A
// hostile file could thus list many buffers over one large external file or one BIN chunk
// and multiply memory; the declared total is capped and only one buffer may use the BIN
// chunk, as the spec demands.
void checkBufferSizes(const nlohmann::json& doc, bool binary, const std::string& name) {
    auto buffers = doc.find("buffers");
    if (buffers == doc.end() || !buffers->is_array()) return;
    std::uint64_t total = 0;
    int binChunkUsers = 0;
    for (const nlohmann::json& buffer : *buffers) {
        if (!buffer.is_object()) continue;
        auto length = buffer.find("byteLength");
        if (length != buffer.end() && length->is_number_unsigned()) {
            const std::uint64_t bytes = length->get<std::uint64_t>();
            total = bytes > kMaxBufferBytes - std::min(total, kMaxBufferBytes) ? kMaxBufferBytes + 1
                                                                               : total + bytes;
            if (total > kMaxBufferBytes)
                throwParseError(name,
                                "buffers declare more than " + std::to_string(kMaxBufferBytes) + " bytes");
        }
        if (binary && !buffer.contains("uri") && ++binChunkUsers > 1)
            throwParseError(name, "more than one buffer refers to the GLB BIN chunk");
    }
}

// Two rewrites, both of parts the reader does not use:
//  - Without TINYGLTF_ENABLE_DRACO (see TinyGltfImplementation.cpp) tinygltf refuses an
//    indices accessor that has no bufferView, which is how KHR_draco_mesh_compression
//    primitives store theirs. The reader takes the faces from the Draco data, so the
//    indices reference is dropped.
//  - "images" is dropped: textures are ignored, and tinygltf takes the address of an
//    image's bufferView bytes without checking that they lie inside the buffer.
// Returns the rewritten JSON, or nothing when no change is needed or the JSON does not
// parse (tinygltf, with the same parser, then reports the error).
std::optional<std::string> simplifyJson(std::span<const std::uint8_t> json, bool binary,
                                        const std::string& name, bool& hadImages) {
    // Always parsed rather than searched for the key names: JSON may spell a key with
    // \u escapes.
    nlohmann::json doc = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return std::nullopt;
    checkBufferSizes(doc, binary, name);
    bool changed = false;
    hadImages = doc.erase("images") > 0;
    changed = hadImages;
    auto meshes = doc.find("meshes");
    if (meshes != doc.end() && meshes->is_array()) {
        for (nlohmann::json& mesh : *meshes) {
            auto primitives = mesh.is_object() ? mesh.find("primitives") : mesh.end();
            if (primitives == mesh.end() || !primitives->is_array()) continue;
            for (nlohmann::json& primitive : *primitives) {
                auto extensions = primitive.is_object() ? primitive.find("extensions") : primitive.end();
                if (extensions == primitive.end() || !extensions->is_object()) continue;
                if (extensions->contains("KHR_draco_mesh_compression") && primitive.erase("indices") > 0)
                    changed = true;
            }
        }
    }
    if (!changed) return std::nullopt;
    return doc.dump();
}

} // namespace

PreparedGltf prepareGltf(std::span<const std::uint8_t> bytes, const std::string& name) {
    checkJsonNesting(bytes, 0, name);
    PreparedGltf prepared;
    prepared.bytes = bytes;
    if (std::optional<std::string> json = simplifyJson(bytes, false, name, prepared.hadImages)) {
        prepared.storage.assign(json->begin(), json->end());
        prepared.bytes = prepared.storage;
    }
    return prepared;
}

// tinygltf forgets the BIN chunk's 8-byte header when it checks the chunk length against
// the file, so it would read up to 8 bytes past the end of a file whose BIN chunk is
// declared too long: the container is checked here first.
PreparedGltf prepareGlb(std::span<const std::uint8_t> bytes, const std::string& name) {
    const std::uint64_t size = bytes.size();
    const std::uint8_t* p = bytes.data();
    if (size < kGlbHeaderBytes) throwParseErrorAtByte(name, size, "truncated GLB header");
    if (readU32(p) != kGlbMagic) throwParseErrorAtByte(name, 0, "not a GLB file (bad magic)");
    const std::uint32_t version = readU32(p + 4);
    if (version != 2) throwParseErrorAtByte(name, 4, "unsupported GLB version " + std::to_string(version));
    const std::uint64_t length = readU32(p + 8);
    if (length > size)
        throwParseErrorAtByte(name, 8,
                              "GLB length " + std::to_string(length) + " exceeds the file size " +
                                  std::to_string(size) + " (truncated file?)");
    if (length < kGlbHeaderBytes + kChunkHeaderBytes) throwParseErrorAtByte(name, 8, "GLB has no JSON chunk");

    const std::uint64_t jsonLength = readU32(p + 12);
    if (readU32(p + 16) != kChunkJson) throwParseErrorAtByte(name, 16, "first GLB chunk is not JSON");
    const std::uint64_t jsonStart = kGlbHeaderBytes + kChunkHeaderBytes;
    if (jsonLength == 0 || jsonLength > length - jsonStart)
        throwParseErrorAtByte(name, 12,
                              "GLB JSON chunk length " + std::to_string(jsonLength) +
                                  " does not fit the GLB length " + std::to_string(length));

    const std::uint64_t binHeader = jsonStart + jsonLength;
    if (binHeader < length) {
        if (length - binHeader < kChunkHeaderBytes)
            throwParseErrorAtByte(name, binHeader, "truncated GLB chunk header");
        const std::uint64_t binLength = readU32(p + binHeader);
        if (readU32(p + binHeader + 4) != kChunkBin)
            throwParseErrorAtByte(name, binHeader + 4, "second GLB chunk is not BIN");
        if (binLength > length - binHeader - kChunkHeaderBytes)
            throwParseErrorAtByte(name, binHeader,
                                  "GLB BIN chunk length " + std::to_string(binLength) +
                                      " does not fit the GLB length " + std::to_string(length));
    }

    const std::span<const std::uint8_t> json = bytes.subspan(jsonStart, jsonLength);
    checkJsonNesting(json, jsonStart, name);

    PreparedGltf prepared;
    prepared.bytes = bytes.first(length);
    prepared.ignoredTrailingBytes = size - length;
    if (std::optional<std::string> rewritten = simplifyJson(json, true, name, prepared.hadImages)) {
        // The JSON chunk must stay a multiple of 4 bytes; spaces are JSON whitespace.
        while (rewritten->size() % 4 != 0) rewritten->push_back(' ');
        const std::uint64_t rest = length - binHeader;
        const std::uint64_t total = jsonStart + rewritten->size() + rest;
        if (total > UINT32_MAX) throwParseError(name, "GLB too large");
        std::vector<std::uint8_t>& out = prepared.storage;
        out.reserve(total);
        out.insert(out.end(), p, p + 8);
        appendU32(out, std::uint32_t(total));
        appendU32(out, std::uint32_t(rewritten->size()));
        appendU32(out, kChunkJson);
        out.insert(out.end(), rewritten->begin(), rewritten->end());
        out.insert(out.end(), p + binHeader, p + length);
        prepared.bytes = out;
    }
    return prepared;
}

} // namespace mrmesh
