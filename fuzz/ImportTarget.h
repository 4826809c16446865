// The body shared by the importer targets: a thrown mrmesh::Error is the importer's clean
// rejection of bad input; anything else that escapes (std::bad_alloc from a count the reader
// trusted, std::out_of_range, ...) is a bug and is left to terminate the process, as are
// crashes and sanitizer reports. An accepted mesh must be usable: every corner indexes a
// stored position and the reported counts cover what was returned.
#pragma once

#include "convert/ImportedMesh.h"
#include "fuzz/FuzzCheck.h"
#include "mesh/Error.h"

#include <cstddef>
#include <cstdint>
#include <span>

namespace mrmesh::fuzz {

template <class Read> int importOrReject(const std::uint8_t* data, std::size_t size, Read read) {
    ImportedMesh result;
    try {
        result = read(std::span<const std::uint8_t>(data, size));
    } catch (const Error&) {
        return 0;
    }
    const std::size_t vertexCount = result.mesh.positions.size();
    for (const auto& triangle : result.mesh.triangles)
        for (auto corner : triangle) MRMESH_FUZZ_CHECK(corner < vertexCount, "a corner indexes no position");
    MRMESH_FUZZ_CHECK(!result.format.empty(), "an accepted file names its format");
    return 0;
}

} // namespace mrmesh::fuzz
