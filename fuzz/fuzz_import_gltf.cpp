// The glTF importer (convert/GltfPrepass.cpp, GltfReader.cpp, tinygltf) on arbitrary bytes:
// GLB when the input starts with the GLB magic "glTF", JSON .gltf otherwise, so one corpus
// holds both forms. External buffers resolve against a folder that does not exist, so a URI
// the fuzzer writes cannot make the run depend on the machine's files (data: URIs still work).
#include "convert/MeshIO.h"
#include "fuzz/ImportTarget.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string kNoFolder = "/nonexistent/mrmesh-fuzz";
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    return mrmesh::fuzz::importOrReject(data, size, [&](std::span<const std::uint8_t> bytes) {
        return binary ? mrmesh::readGlb(bytes, "fuzz.glb", kNoFolder)
                      : mrmesh::readGltf(bytes, "fuzz.gltf", kNoFolder);
    });
}
