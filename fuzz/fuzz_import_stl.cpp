// The STL importer (convert/StlReader.cpp) on arbitrary bytes: a clean mesh or a thrown
// mrmesh::Error, nothing else (fuzz/ImportTarget.h).
#include "convert/MeshIO.h"
#include "fuzz/ImportTarget.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return mrmesh::fuzz::importOrReject(
        data, size, [](std::span<const std::uint8_t> bytes) { return mrmesh::readStl(bytes, "fuzz.stl"); });
}
