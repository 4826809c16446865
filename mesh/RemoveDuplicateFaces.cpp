#include "mesh/RemoveDuplicateFaces.h"

#include "mesh/OpenHashIndex.h"

#include <algorithm>

namespace mrmesh {

std::uint64_t removeDuplicateFaces(TriangleMesh& mesh) {
    std::vector<Triangle> sorted(mesh.triangles);
    for (Triangle& t : sorted) std::sort(t.begin(), t.end());
    OpenHashIndex firstFace(sorted.size());
    std::size_t kept = 0;
    for (std::uint32_t f = 0; f < sorted.size(); ++f) {
        const Triangle& key = sorted[f];
        const std::uint64_t hash = mixBits(mixBits(std::uint64_t(key[0]) << 32 | key[1]) ^ key[2]);
        if (firstFace.findOrInsert(hash, f, [&](std::uint32_t g) { return sorted[g] == key; }) == f)
            mesh.triangles[kept++] = mesh.triangles[f];
    }
    const std::size_t removed = mesh.triangles.size() - kept;
    mesh.triangles.resize(kept);
    return removed;
}

} // namespace mrmesh
