// Work on the raw bytes of a .gltf or .glb before tinygltf sees them: checks for faults
// tinygltf 2.7 does not catch itself, and rewrites of the JSON that avoid its weak spots.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrmesh {

struct PreparedGltf {
    std::span<const std::uint8_t> bytes; // what to hand to tinygltf
    std::vector<std::uint8_t> storage;   // owns `bytes` when the input was rewritten
    std::uint64_t ignoredTrailingBytes = 0;
    bool hadImages = false; // the images were removed before tinygltf saw them
};

// Checks the JSON's nesting and removes what tinygltf would mishandle and the reader does
// not use: the images and the "indices" of KHR_draco_mesh_compression primitives (see the
// .cpp). `bytes` must outlive the result.
PreparedGltf prepareGltf(std::span<const std::uint8_t> bytes, const std::string& name);

// Validates the GLB header and chunk headers, then prepares the JSON chunk as above.
PreparedGltf prepareGlb(std::span<const std::uint8_t> bytes, const std::string& name);

} // namespace mrmesh
